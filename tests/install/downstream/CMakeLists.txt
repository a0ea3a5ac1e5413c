# A project outside fipsph's tree, built against the installed package (find_package(fipsph)):
# it registers a treatment of its own and runs a scene with it.
cmake_minimum_required(VERSION 3.20)
project(fipsph_downstream LANGUAGES CXX C)
set(CMAKE_CXX_STANDARD 20)
find_package(fipsph 0.1 REQUIRED)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE fipsph::app)
