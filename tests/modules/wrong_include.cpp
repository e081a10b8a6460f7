// Compiled with demo's include root only (ctest modules.wrong_include): demo may not
// include geometry (docs/architecture.md), so this must fail to compile, naming the file.
#include "geometry/mesh.hpp"
