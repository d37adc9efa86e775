find_package(GTest REQUIRED)
file(GLOB UNIT_TESTS CONFIGURE_DEPENDS adapter/*.cpp)
add_executable(adapter_tests ${UNIT_TESTS})
target_link_libraries(adapter_tests PRIVATE soilcfd::adapter GTest::gtest)
target_compile_definitions(adapter_tests PRIVATE SOILCFD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(adapter_tests PROPERTIES LABELS unit)
# The point-to-point exchange on 3 ranks against the serial mapping (ParallelExchangeTest).
find_program(MPIEXEC_BIN NAMES mpiexec mpirun)
add_test(NAME parallel_exchange_3_ranks
         COMMAND ${MPIEXEC_BIN} --oversubscribe --allow-run-as-root --mca btl self,vader
                 --mca btl_tcp_if_include lo --mca oob_tcp_if_include lo -np 3 $<TARGET_FILE:adapter_tests>
                 --gtest_filter=Models/ParallelExchange.*)
set_tests_properties(parallel_exchange_3_ranks PROPERTIES LABELS unit TIMEOUT 300)
# The bootstrap's deb-src entries from the machine's own apt sources (on copies of them).
add_test(NAME bootstrap_sources COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/bootstrap_sources.sh)
set_tests_properties(bootstrap_sources PROPERTIES LABELS unit TIMEOUT 60)
# The manual's relative links name files of the checkout; README.md stays an entry page.
add_test(NAME docs_links COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/docs_links.py ${CMAKE_SOURCE_DIR})
set_tests_properties(docs_links PROPERTIES LABELS unit TIMEOUT 60)
# build/adapter/steady_bed (the closure's own fluidised bed) against the closed form of `stokes`
add_test(NAME steady_bed COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/steady_bed_check.py $<TARGET_FILE:steady_bed>)
set_tests_properties(steady_bed PROPERTIES LABELS unit TIMEOUT 60)
# The sandpile's shape measures (repose angles, the height's ring ratio) on exact surfaces
add_test(NAME pile_shape COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/pile_shape_check.py)
set_tests_properties(pile_shape PROPERTIES LABELS unit TIMEOUT 60)

if(SOILCFD_WITH_HOSTS)
  add_subdirectory(integration)
endif()
