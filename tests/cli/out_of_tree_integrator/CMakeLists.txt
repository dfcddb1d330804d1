# An integrator built outside glint's tree, as a user would: it declares what it covers and what it
# costs, and the auto integrator must pick it where it is the cheapest that covers a scene.
cmake_minimum_required(VERSION 3.25)
project(glint_flat_integrator LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(glint 0.1 REQUIRED)
glint_add_plugin(integrator_flat flat.cpp)
