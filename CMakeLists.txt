cmake_minimum_required(VERSION 3.25)
project(ccpilot VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The app and the benchmark land directly in the build directory (build/ccpilot).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(pugixml REQUIRED)
find_package(SUMO CONFIG REQUIRED PATHS /usr/share/sumo/cmake)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(PNG REQUIRED)
find_package(X11 REQUIRED)  # the screen size and whether the display opens, for sumo-gui

add_compile_options(-Wall -Wextra -Wpedantic)

# Layers, each depending only on those below it:
# geometry (std + Eigen) <- control <- sumo (the only libsumo/libtraci user) <- app.
function(ccpilot_layer name)
  cmake_parse_arguments(L "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  add_library(ccpilot_${name} STATIC ${sources})
  target_include_directories(ccpilot_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(ccpilot_${name} PUBLIC ${L_DEPS})
  set_target_properties(ccpilot_${name} PROPERTIES LINKER_LANGUAGE CXX)
endfunction()

ccpilot_layer(geometry DEPS Eigen3::Eigen)
# The planner never reads errno: a square root is then one instruction, with
# no test and call of libm's sqrt for errno on every one of them.
target_compile_options(ccpilot_geometry PRIVATE -fno-math-errno)
ccpilot_layer(control DEPS ccpilot_geometry nlohmann_json::nlohmann_json)
ccpilot_layer(sumo DEPS ccpilot_control SUMO::libsumocpp SUMO::libtracicpp nlohmann_json::nlohmann_json pugixml::pugixml
  X11::X11)
ccpilot_layer(app DEPS ccpilot_sumo CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(ccpilot_app PRIVATE
  CCPILOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CCPILOT_VERSION="${PROJECT_VERSION}")

add_executable(ccpilot apps/ccpilot_main.cpp)
target_link_libraries(ccpilot PRIVATE ccpilot_app)

# `cmake --install build --prefix P`: P/bin/ccpilot finds the scenarios and the
# plot scripts in P/share/ccpilot (src/app/shipped_files.cpp), from any directory.
install(TARGETS ccpilot RUNTIME DESTINATION bin)
install(DIRECTORY sumo_scenarios DESTINATION share/ccpilot)
file(GLOB plot_scripts CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scripts/plot_*.py)
install(PROGRAMS ${plot_scripts} DESTINATION share/ccpilot/scripts)

file(GLOB bench_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
add_executable(ccpilot_bench ${bench_sources})
target_link_libraries(ccpilot_bench PRIVATE ccpilot_sumo benchmark::benchmark)

enable_testing()
include(GoogleTest)
foreach(layer geometry control sumo app)
  file(GLOB test_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/${layer}/*.cpp)
  if(test_sources)
    add_executable(test_${layer} ${test_sources})
    target_link_libraries(test_${layer} PRIVATE ccpilot_${layer} GTest::gtest GTest::gtest_main)
    target_compile_definitions(test_${layer} PRIVATE
      CCPILOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CCPILOT_BINARY="$<TARGET_FILE:ccpilot>")
    add_dependencies(test_${layer} ccpilot)
    # One process per test: libsumo holds one simulation per process.
    # Gui.* need an X display: they run under xvfb-run below.
    gtest_discover_tests(test_${layer} TEST_PREFIX "${layer}." DISCOVERY_TIMEOUT 60 TEST_FILTER "-Gui.*"
      PROPERTIES LABELS ${layer} ENVIRONMENT "SUMO_HOME=/usr/share/sumo")
  endif()
endforeach()
target_link_libraries(test_sumo PRIVATE PNG::PNG)  # reads replay screenshots
target_compile_definitions(test_app PRIVATE CCPILOT_BUILD_DIR="${CMAKE_BINARY_DIR}")  # installs it in a scratch prefix
add_test(NAME sumo.Gui COMMAND xvfb-run -a -s "-screen 0 1280x800x24" $<TARGET_FILE:test_sumo> --gtest_filter=Gui.*)
set_tests_properties(sumo.Gui PROPERTIES LABELS sumo ENVIRONMENT "SUMO_HOME=/usr/share/sumo" TIMEOUT 600 RUN_SERIAL TRUE)
# The shipped scenarios regenerate byte-identically and run to their ends under SUMO alone.
add_test(NAME scenarios.SumoAlone COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/sumo_scenarios/check.py)
set_tests_properties(scenarios.SumoAlone PROPERTIES LABELS sumo ENVIRONMENT "SUMO_HOME=/usr/share/sumo")

# Sweeps on a real one-node Slurm (scripts/slurm-local.sh, root): fails, not skips, where Slurm cannot run.
add_test(NAME slurm.SweepOnSlurm COMMAND bash ${PROJECT_SOURCE_DIR}/tests/slurm/sweep_on_slurm.sh $<TARGET_FILE:ccpilot>)
set_tests_properties(slurm.SweepOnSlurm PROPERTIES LABELS slurm TIMEOUT 1800 ENVIRONMENT "SUMO_HOME=/usr/share/sumo")
