// Compiled with demo's include root only (ctest modules.right_include): demo may include
// core, so this compiles; the control of modules.wrong_include.
#include "core/error.hpp"
