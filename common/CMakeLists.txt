# common: what every module below uses and that belongs to none of them: simulation time
# (sim_time.h), the error kinds (errors.h), unit conversions and the angle wrap (units.h).
# Header-only; depends on the C++ standard library only.
add_library(teleopsim_common INTERFACE)
target_include_directories(teleopsim_common INTERFACE ${PROJECT_SOURCE_DIR})
