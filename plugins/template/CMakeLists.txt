# A glint plugin built outside glint's tree: copy this folder, rename, and build with
#   cmake -S . -B build -G Ninja -Dglint_DIR=/path/to/glint/build   (or an install's lib/cmake/glint)
#   cmake --build build
# then render with `glint render scene.json --plugin-path build` (or set GLINT_PLUGIN_PATH).
cmake_minimum_required(VERSION 3.25)
project(glint_blend_texture LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(glint 0.1 REQUIRED)
glint_add_plugin(texture_blend blend.cpp)
