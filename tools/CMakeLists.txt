# Benchmark helpers (tools/benchmark.py). glint_embree_raycast is the raw-Embree peer of the mesh
# benchmark: it links Embree, oneTBB and tinygltf directly, not libglint, so that its process
# holds nothing but what casting the rays needs.
add_executable(glint_embree_raycast embree_raycast.cpp)
target_link_libraries(glint_embree_raycast PRIVATE embree TBB::tbb TinyGLTF::TinyGLTF glm::glm
                      nlohmann_json::nlohmann_json)
target_compile_options(glint_embree_raycast PRIVATE -Wall -Wextra)
