cmake_minimum_required(VERSION 3.25)
project(ehsa_consumer LANGUAGES CXX)
find_package(ehsa_phm 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
# Every exported library: ehsa::sim brings ehsa::plant and ehsa::core with it, but they are
# named to show what a rig project links.
target_link_libraries(consumer PRIVATE ehsa::core ehsa::eval ehsa::plant ehsa::sim)
