add_executable(ehsa-demo main.cpp)
target_link_libraries(ehsa-demo PRIVATE ehsa::core ehsa::eval)
ehsa_target_defaults(ehsa-demo)
