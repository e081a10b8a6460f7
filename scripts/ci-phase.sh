# Sourced by .ci/run and scripts/ci-sanitizers: `phase <name> <command...>` runs one CI
# phase and prints its wall time, the CPU time of its processes and the load average
# before and after (the machine may be shared: the CPU time is what compares).
ci_load() { cut -d' ' -f1-3 /proc/loadavg; }
# CPU seconds of this shell's finished (waited-for) children, user + system.
ci_cpu() {
  local f
  read -ra f <<<"$(sed 's/^.*) //' /proc/$$/stat)"
  echo $(( (f[13] + f[14]) / $(getconf CLK_TCK) ))
}
phase() {
  local name="$1" start cpu rc
  shift
  echo "ci: $name: start (load $(ci_load))"
  start=$(date +%s)
  cpu=$(ci_cpu)
  "$@"
  rc=$?
  echo "ci: $name took $(( $(date +%s) - start )) s wall, $(( $(ci_cpu) - cpu )) s CPU (exit $rc, load $(ci_load))"
  return "$rc"
}
