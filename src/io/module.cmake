# io: the file formats of the stages' data: pose CSV, scene JSON, path JSON, trajectory
# JSON/CSV, joint-limit YAML, and SVG charts. The stages themselves read no files of these
# formats; the C facade and the report do, through here.
dp_module(io
  DEPENDS core demo geometry plan robot
  SOURCES
    pose_csv.cpp scene_json.cpp path_json.cpp path_json_read.cpp trajectory_file.cpp
    joint_limits_yaml.cpp
    # SVG plots (svg_chart.hpp): no plotting dependency, deterministic text.
    svg_text.cpp svg_layout.cpp svg_chart.cpp)
