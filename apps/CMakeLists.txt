# The command-line program: build/apps/granmix (run, info).
add_executable(granmix granmix.cpp)
target_link_libraries(granmix PRIVATE granmix_driver CLI11::CLI11 granmix_warnings)
