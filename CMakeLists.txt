cmake_minimum_required(VERSION 3.25)
project(shockfrac VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Instruction set: the highest x86-64 level the build machine runs: v4 (AVX-512: the fluid
# kernels take 8 doubles per vector), v3 (AVX2, FMA), else the portable v2.
set(SHOCKFRAC_ARCH "auto" CACHE STRING "Target -march (auto | x86-64-v2 | x86-64-v3 | x86-64-v4 | native | none)")
if(SHOCKFRAC_ARCH STREQUAL "auto")
  include(CheckCXXSourceRuns)
  check_cxx_source_runs("int main(){return (__builtin_cpu_supports(\"avx512f\") && __builtin_cpu_supports(\"avx512vl\") && __builtin_cpu_supports(\"avx512bw\") && __builtin_cpu_supports(\"avx512dq\") && __builtin_cpu_supports(\"avx512cd\")) ? 0 : 1;}"
                        SHOCKFRAC_HOST_HAS_AVX512)
  check_cxx_source_runs("int main(){return (__builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\")) ? 0 : 1;}"
                        SHOCKFRAC_HOST_HAS_AVX2)
  if(SHOCKFRAC_HOST_HAS_AVX512)
    set(SHOCKFRAC_ARCH_RESOLVED x86-64-v4)
  elseif(SHOCKFRAC_HOST_HAS_AVX2)
    set(SHOCKFRAC_ARCH_RESOLVED x86-64-v3)
  else()
    set(SHOCKFRAC_ARCH_RESOLVED x86-64-v2)
  endif()
else()
  set(SHOCKFRAC_ARCH_RESOLVED ${SHOCKFRAC_ARCH})
endif()

find_package(OpenMP REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
# HDF5's C library for checkpoints (physics.md 6.6); Debian keeps the serial build apart.
find_path(HDF5_INCLUDE_DIR hdf5.h PATH_SUFFIXES hdf5/serial REQUIRED)
find_library(HDF5_LIBRARY NAMES hdf5_serial hdf5 PATH_SUFFIXES hdf5/serial REQUIRED)
# Distributed runs (design.md 6; src/par): on when MPI is found; off builds one-rank runs.
set(MPI_CXX_SKIP_MPICXX ON) # the C API only
find_package(MPI COMPONENTS CXX QUIET)
option(SHOCKFRAC_MPI "Distributed runs with MPI (src/par)" ${MPI_CXX_FOUND})
if(SHOCKFRAC_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

add_library(shockfrac_warnings INTERFACE)
target_compile_options(shockfrac_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
# sqrt without errno: lets the compiler vectorise the flux and element kernels (no other effect:
# shockfrac never reads errno).
target_compile_options(shockfrac_warnings INTERFACE -fno-math-errno)
if(NOT SHOCKFRAC_ARCH_RESOLVED STREQUAL "none")
  target_compile_options(shockfrac_warnings INTERFACE -march=${SHOCKFRAC_ARCH_RESOLVED})
endif()

# The library: one static library per module under src/ (namespaces follow folders), linked
# along design.md section 2's arrows, so that the linker refuses a call against them (fluid
# cannot link solid, and so on). Every module compiles with the same flags and definitions.
add_library(shockfrac_common INTERFACE)
target_include_directories(shockfrac_common INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(shockfrac_common INTERFACE
  OpenMP::OpenMP_CXX Eigen3::Eigen fmt::fmt spdlog::spdlog nlohmann_json::nlohmann_json)
target_compile_definitions(shockfrac_common INTERFACE
  SHOCKFRAC_VERSION="${PROJECT_VERSION}")

# shockfrac_module(NAME [module it links]...): src/NAME/*.cpp as shockfrac_NAME.
function(shockfrac_module name)
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  add_library(shockfrac_${name} STATIC ${sources})
  target_link_libraries(shockfrac_${name} PUBLIC shockfrac_common PRIVATE shockfrac_warnings)
  foreach(dependency ${ARGN})
    target_link_libraries(shockfrac_${name} PUBLIC shockfrac_${dependency})
  endforeach()
  # The arrow check, built with everything: the module's archive linked whole against only the
  # modules it names, so that a call into any other module is an undefined reference that fails
  # the build. (scripts/check_module_arrows.py, a test, checks the includes and these lists.)
  add_executable(shockfrac_arrows_${name} ${PROJECT_SOURCE_DIR}/cmake/arrow_check.cpp)
  target_link_libraries(shockfrac_arrows_${name} PRIVATE
    "$<LINK_LIBRARY:WHOLE_ARCHIVE,shockfrac_${name}>")
  set_target_properties(shockfrac_arrows_${name} PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/arrows)
endfunction()

shockfrac_module(core)
shockfrac_module(par core)
target_compile_definitions(shockfrac_par PRIVATE SHOCKFRAC_MPI=$<BOOL:${SHOCKFRAC_MPI}>)
if(SHOCKFRAC_MPI)
  target_link_libraries(shockfrac_par PRIVATE MPI::MPI_CXX)
endif()
shockfrac_module(waveform core)
shockfrac_module(fluid waveform core)
shockfrac_module(solid core)
shockfrac_module(coupling fluid solid)
shockfrac_module(diagnostics fluid solid)
shockfrac_module(io core waveform fluid solid coupling)
target_include_directories(shockfrac_io PRIVATE ${HDF5_INCLUDE_DIR})
target_link_libraries(shockfrac_io PRIVATE ${HDF5_LIBRARY})
shockfrac_module(run coupling fluid solid waveform diagnostics io par)
shockfrac_module(study run io)
target_include_directories(shockfrac_solid SYSTEM PRIVATE ${GMSH_INCLUDE_DIR})
target_link_libraries(shockfrac_solid PRIVATE ${GMSH_LIBRARY})
# The solid's element partition over ranks (src/solid/partition.cpp): METIS when found, else
# recursive coordinate bisection.
find_path(METIS_INCLUDE_DIR metis.h)
find_library(METIS_LIBRARY metis)
if(METIS_INCLUDE_DIR AND METIS_LIBRARY)
  target_include_directories(shockfrac_solid SYSTEM PRIVATE ${METIS_INCLUDE_DIR})
  target_link_libraries(shockfrac_solid PRIVATE ${METIS_LIBRARY})
  target_compile_definitions(shockfrac_solid PRIVATE SHOCKFRAC_METIS=1)
else()
  target_compile_definitions(shockfrac_solid PRIVATE SHOCKFRAC_METIS=0)
endif()
target_link_libraries(shockfrac_io PRIVATE yaml-cpp)

# Provenance (src/run/provenance.cpp): commit, dirty tree and build configuration, refreshed at
# every build into build/generated/build_info.hpp.
string(TOUPPER "${CMAKE_BUILD_TYPE}" SHOCKFRAC_BUILD_TYPE_UPPER)
set(SHOCKFRAC_FLAGS_USED "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${SHOCKFRAC_BUILD_TYPE_UPPER}} -fno-math-errno")
if(NOT SHOCKFRAC_ARCH_RESOLVED STREQUAL "none")
  string(APPEND SHOCKFRAC_FLAGS_USED " -march=${SHOCKFRAC_ARCH_RESOLVED}")
endif()
add_custom_target(shockfrac_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${CMAKE_BINARY_DIR}/generated/build_info.hpp
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          -DBUILD_TYPE=${CMAKE_BUILD_TYPE} "-DFLAGS=${SHOCKFRAC_FLAGS_USED}"
          -DSIMD_TARGET=${SHOCKFRAC_ARCH_RESOLVED} -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/build_info.hpp
  COMMENT "Build provenance")
add_dependencies(shockfrac_run shockfrac_build_info)
target_include_directories(shockfrac_run PRIVATE ${CMAKE_BINARY_DIR}/generated)

# The umbrella the command-line program, the tests and the benches link.
add_library(shockfrac INTERFACE)
target_link_libraries(shockfrac INTERFACE shockfrac_study shockfrac_run)

# The command-line program: build/bin/shockfrac.
file(GLOB SHOCKFRAC_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/*.cpp)
add_executable(shockfrac_cli ${SHOCKFRAC_APP_SOURCES})
set_target_properties(shockfrac_cli PROPERTIES OUTPUT_NAME shockfrac)
target_link_libraries(shockfrac_cli PRIVATE shockfrac CLI11::CLI11 shockfrac_warnings)

# The plotting scripts beside the program, where apps/plot_script.cpp looks for them (unless
# SHOCKFRAC_SCRIPTS names another folder): <bindir>/../share/shockfrac/scripts, in the build tree
# (copied on every build that changed one) and in an installation.
file(GLOB SHOCKFRAC_PLOT_SCRIPTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scripts/*.py)
set(SHOCKFRAC_SCRIPTS_COPY ${CMAKE_BINARY_DIR}/share/shockfrac/scripts)
add_custom_command(OUTPUT ${SHOCKFRAC_SCRIPTS_COPY}/.copied
  COMMAND ${CMAKE_COMMAND} -E make_directory ${SHOCKFRAC_SCRIPTS_COPY}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${SHOCKFRAC_PLOT_SCRIPTS} ${SHOCKFRAC_SCRIPTS_COPY}
  COMMAND ${CMAKE_COMMAND} -E touch ${SHOCKFRAC_SCRIPTS_COPY}/.copied
  DEPENDS ${SHOCKFRAC_PLOT_SCRIPTS})
add_custom_target(shockfrac_scripts ALL DEPENDS ${SHOCKFRAC_SCRIPTS_COPY}/.copied)
add_dependencies(shockfrac_cli shockfrac_scripts)
install(TARGETS shockfrac_cli RUNTIME DESTINATION bin)
install(FILES ${SHOCKFRAC_PLOT_SCRIPTS} DESTINATION share/shockfrac/scripts)

option(SHOCKFRAC_BUILD_TESTS "Build the tests" ON)
if(SHOCKFRAC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(python)

option(SHOCKFRAC_BUILD_BENCH "Build the benchmarks" ON)
if(SHOCKFRAC_BUILD_BENCH)
  add_subdirectory(bench)
endif()
