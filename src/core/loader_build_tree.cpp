// Compiled once per library target: the internal test library gets the build tree's
// helpers' folder (DEMOPLAN_BUILD_TREE_LOADER_DIR), the shipped libraries an empty string, so no
// build path is baked into what is installed.
namespace dp {
#ifdef DEMOPLAN_BUILD_TREE_LOADER_DIR
extern const char *const build_tree_loader_dir = DEMOPLAN_BUILD_TREE_LOADER_DIR;
#else
extern const char *const build_tree_loader_dir = "";
#endif
}  // namespace dp
