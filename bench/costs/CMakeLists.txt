# bench/costs: the adapter's cost per particle per coupling, measured without the hosts
# (bench/coupling_costs.sh runs it and plots the result).
add_executable(coupling_costs coupling_costs.cpp)
target_include_directories(coupling_costs PRIVATE ${PROJECT_SOURCE_DIR}/tests/adapter)
target_link_libraries(coupling_costs PRIVATE soilcfd::adapter)
set_target_properties(coupling_costs PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# The fix's per-step drag (GrainDrag) on a settling cloud, without the hosts
add_executable(drag_step drag_step.cpp)
target_link_libraries(drag_step PRIVATE soilcfd::adapter)
set_target_properties(drag_step PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
