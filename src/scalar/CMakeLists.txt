# scalar: passive tracers (advection, diffusion, the SUNDIALS integrator). Depends on core and SUNDIALS
# only: it receives face mass fluxes, void densities and inflow values as core fields, never a flow object.
add_library(freeboard_scalar STATIC
  carrier_density.cpp
  sub_step_plan.cpp
  sundials_handles.cpp
  tracer_advection.cpp
  tracer_diffusion.cpp
  tracer_injection.cpp
  tracer_integrator.cpp
  tracer_rates.cpp
  tracer_transport.cpp)
target_link_libraries(freeboard_scalar PUBLIC freeboard_core
  SUNDIALS::arkode SUNDIALS::nvecserial SUNDIALS::sunlinsolspgmr)
