# ode_trace: an LD_PRELOAD library that writes what a server hands ODE in every
# step (ode_trace.cpp), for comparing simserver-lite with the stock rcssserver3d
# bit for bit. A development tool; no test loads it. Not built with sanitizers
# (it is preloaded into servers that are not).
add_library(rc3d_ode_trace MODULE ode_trace.cpp)
set_target_properties(rc3d_ode_trace PROPERTIES OUTPUT_NAME ode_trace)
target_compile_options(rc3d_ode_trace PRIVATE -Wall -Wextra -Wpedantic
  $<$<BOOL:${RC3D_WERROR}>:-Werror>)
target_link_libraries(rc3d_ode_trace PRIVATE PkgConfig::ODE ${CMAKE_DL_LIBS})
