# Sources of the geometry module.
target_sources(demoplan_objects PRIVATE)
