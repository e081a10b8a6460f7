# report: report.html and its SVG plots. Like task it reads a run only through the public
# C calls; it draws with io's SVG charts.
dp_module(report
  DEPENDS core io task
  SOURCES plot_ranking.cpp plot_path.cpp plot_joints.cpp plot_clearance.cpp report_html.cpp)
