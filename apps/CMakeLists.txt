# The command-line program: build/apps/granmix (run, analyze, plot, study, info).
include(GNUInstallDirs)
add_executable(granmix granmix.cpp)
granmix_sanitized_at_O0(granmix.cpp)
target_link_libraries(granmix PRIVATE granmix_driver granmix_study CLI11::CLI11 granmix_warnings)
# An installed granmix finds the plot script in <prefix>/share/granmix (see src/study/plot_script.hpp).
# Keep the link-time library paths (Kokkos in /opt/granmix-deps) in the installed binary.
set_target_properties(granmix PROPERTIES INSTALL_RPATH_USE_LINK_PATH TRUE)
install(TARGETS granmix RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS scripts/plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/granmix)
