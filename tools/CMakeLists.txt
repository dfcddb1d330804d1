# Benchmark helpers. glint_embree_raycast is the raw-Embree peer of the mesh benchmark
# (tools/benchmark.py): it loads meshes with libglint's glTF reader and calls Embree directly.
add_executable(glint_embree_raycast embree_raycast.cpp)
target_link_libraries(glint_embree_raycast PRIVATE glint::glint embree TBB::tbb)
target_compile_options(glint_embree_raycast PRIVATE -Wall -Wextra)
