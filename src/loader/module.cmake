# loader: the isolated loader's helper programs (core/isolated_loader.hpp), which parse a
# mesh (geometry) or a calibration file (vision) in a child process. Not part of the
# library: installed in <libdir>/demoplan/ next to it (src/CMakeLists.txt).
dp_module(loader
  TARGET demoplan_loader_main
  STATIC
  DEPENDS core geometry vision
  SOURCES loader_main.cpp)
