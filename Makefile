# The two user commands: `make demo` and `make test`. Both install missing
# dependencies (scripts/install-deps, apt-get), configure and build with CMake, then run.
BUILD_DIR ?= build
ASAN_DIR ?= build-asan
TSAN_DIR ?= build-tsan
TIDY_DIR ?= build-tidy
FUZZ_SECONDS ?= 60
BUILD_TYPE ?= Release
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=

.PHONY: all deps configure build demo test format lint asan-configure asan-build test-asan fuzz-build fuzz tsan-build test-tsan bench install clean python-cdecl rust-bindgen

all: build

deps:
	scripts/install-deps

configure: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

demo: build
	scripts/demo $(BUILD_DIR)

test: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS)

# One clang build under ASan+UBSan ($(ASAN_DIR), DEMOPLAN_FUZZ) serves both the unit and
# C API tests and the libFuzzer targets of tests/fuzz: every object carries the sanitizers
# and libFuzzer's coverage hooks, only the fuzzers link libFuzzer. -O2 (at -O1 clang left
# Eigen's small-vector code out of line: a geometry test took 260 s, most of it in Eigen's
# evaluators) with line tables only (enough for the sanitizers' stacks), no benchmarks.
SAN_OPT = -O2 -gline-tables-only -DNDEBUG
ASAN_CMAKE = -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Release \
  "-DCMAKE_CXX_FLAGS_RELEASE=$(SAN_OPT)" "-DCMAKE_C_FLAGS_RELEASE=$(SAN_OPT)" \
  -DDEMOPLAN_FUZZ=ON -DDEMOPLAN_BUILD_BENCH=OFF $(CMAKE_FLAGS)
SAN_ENV = ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitizers/lsan.supp OPENCV_VIDEOIO_PRIORITY_GSTREAMER=0

asan-configure:
	scripts/install-deps --clang
	cmake -S . -B $(ASAN_DIR) $(ASAN_CMAKE)

# The unit and C API tests (and the CLI's) under ASan+UBSan; the fuzzers are built too.
# (Python tests would need the sanitizer runtime preloaded into the interpreter, and the
# consumer tests re-install the tree; both run in `make test`.)
asan-build: asan-configure
	cmake --build $(ASAN_DIR) -j $(JOBS)

test-asan: asan-build
	$(SAN_ENV) ctest --test-dir $(ASAN_DIR) --output-on-failure -j $(JOBS) -E '^(python|consumer)'

# Every libFuzzer target for FUZZ_SECONDS from its committed seeds (scripts/fuzz; new
# inputs and findings in $(ASAN_DIR)). fuzz-build builds only the library and fuzzers.
fuzz-build: asan-configure
	cmake --build $(ASAN_DIR) -j $(JOBS) --target fuzzers

fuzz: fuzz-build
	scripts/fuzz $(ASAN_DIR) $(FUZZ_SECONDS)

# The thread tests (capi_threads, capi_determinism, capi_vision_threads: the vision
# module's load raced by 8 threads) under ThreadSanitizer (clang); only they, the library,
# the vision module and the loader helpers are built.
tsan-build:
	scripts/install-deps --clang
	cmake -S . -B $(TSAN_DIR) -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
	  -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=$(SAN_OPT)" \
	  "-DCMAKE_C_FLAGS_RELEASE=$(SAN_OPT)" -DDEMOPLAN_TSAN=ON \
	  -DDEMOPLAN_BUILD_BENCH=OFF -DDEMOPLAN_BUILD_TOOLS=OFF $(CMAKE_FLAGS)
	cmake --build $(TSAN_DIR) -j $(JOBS) --target capi_threads capi_determinism capi_vision_threads

test-tsan: tsan-build
	TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$(CURDIR)/tests/sanitizers/tsan.supp" \
	  ctest --test-dir $(TSAN_DIR) --output-on-failure -R '^capi_(threads|determinism|vision_threads)$$'

# Style and static analysis with Debian's clang-format and clang-tidy 14 (install-deps
# --clang): `make format` rewrites the C and C++ sources in the style of .clang-format;
# `make lint` changes nothing and fails on a file not so formatted (scripts/format
# --check) or on a clang-tidy finding in the library or the tool (scripts/tidy, the
# checks of .clang-tidy; its compile commands in $(TIDY_DIR)). CI runs `make lint`.
format:
	scripts/install-deps --clang
	scripts/format

lint:
	scripts/install-deps --clang
	scripts/format --check
	scripts/tidy $(TIDY_DIR)

bench: build
	scripts/bench $(BUILD_DIR)

# Regenerates the Python binding's declarations from include/demoplan.h (after a header
# change; python.test_cdecl fails until this is run and the file committed).
python-cdecl: deps
	/usr/bin/python3 bindings/python/gen_cdecl.py

# Regenerates the Rust binding's raw declarations from include/demoplan.h with Debian's
# bindgen (after a header change; rust.bindings fails until this is run and the file
# committed).
rust-bindgen: deps
	bindings/rust/gen-bindings.sh

install: build
	cmake --install $(BUILD_DIR)

clean:
	rm -rf $(BUILD_DIR) $(ASAN_DIR) $(TSAN_DIR) $(TIDY_DIR)
