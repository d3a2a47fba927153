# One GoogleTest executable per folder: tests/<tier>/<module>/*.cpp -> test_<tier>_<module>.
find_package(GTest REQUIRED)
include(GoogleTest)

function(shockfrac_add_test_folder tier folder)
  file(GLOB sources CONFIGURE_DEPENDS ${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  get_filename_component(module ${folder} NAME)
  set(target test_${tier}_${module})
  add_executable(${target} ${sources})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${target} PRIVATE shockfrac GTest::gtest GTest::gtest_main GTest::gmock shockfrac_warnings)
  target_compile_definitions(${target} PRIVATE SHOCKFRAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               SHOCKFRAC_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
                                               SHOCKFRAC_BINARY="$<TARGET_FILE:shockfrac_cli>")
  add_dependencies(${target} shockfrac_cli)
  # One thread per test process: ctest runs several at once, and spinning OpenMP teams on an
  # oversubscribed machine slow down by orders of magnitude.
  gtest_discover_tests(${target} PROPERTIES LABELS ${tier} ENVIRONMENT "OMP_NUM_THREADS=1" DISCOVERY_TIMEOUT 60)
endfunction()

foreach(tier unit verification regression)
  file(GLOB folders LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${tier}/*)
  foreach(folder ${folders})
    if(IS_DIRECTORY ${folder})
      shockfrac_add_test_folder(${tier} ${folder})
    endif()
  endforeach()
endforeach()

# design.md section 2's module arrows: the includes and the module links follow them, and the
# check itself tells a broken tree from a clean one (the linker's half: CMakeLists.txt).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME module_arrows
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_module_arrows.py
                 ${PROJECT_SOURCE_DIR})
add_test(NAME module_arrows_self_test
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_module_arrows.py
                 --self-test)
# The linker's half can fail: coupling's archive linked whole without fluid and solid (as if
# its arrows were cut) leaves undefined references into them.
add_test(NAME module_arrows_link_refuses
         COMMAND ${CMAKE_CXX_COMPILER} $<TARGET_OBJECTS:shockfrac_arrows_coupling> -o
                 ${CMAKE_CURRENT_BINARY_DIR}/arrows_link_refuses -fopenmp -Wl,--whole-archive
                 $<TARGET_FILE:shockfrac_coupling> -Wl,--no-whole-archive
                 $<TARGET_FILE:shockfrac_core> $<TARGET_LINKER_FILE:fmt::fmt>)
set_tests_properties(module_arrows_link_refuses PROPERTIES
  PASS_REGULAR_EXPRESSION "undefined reference to `shockfrac::(fluid|solid)::")
set_tests_properties(module_arrows module_arrows_self_test module_arrows_link_refuses
                     PROPERTIES LABELS unit)
# The soak's memory check (scripts/soak.sh in make validate) tells a leak from a flat run.
add_test(NAME memory_growth_self_test
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_memory_growth.py
                 --self-test)
set_tests_properties(memory_growth_self_test PROPERTIES LABELS unit)

# Distributed runs (src/par, design.md 6): programs and runs under mpirun, as root in CI.
if(SHOCKFRAC_MPI)
  set(SHOCKFRAC_MPI_TEST_ENV "OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_mpi_yield_when_idle=1")
  add_executable(test_mpi_par_ranks ${CMAKE_CURRENT_SOURCE_DIR}/mpi/par_ranks.cpp)
  target_link_libraries(test_mpi_par_ranks PRIVATE shockfrac_par shockfrac_warnings)
  foreach(ranks 3 4)
    add_test(NAME mpi_par_ranks_${ranks}
             COMMAND ${MPIEXEC_EXECUTABLE} -n ${ranks} --oversubscribe $<TARGET_FILE:test_mpi_par_ranks>)
    set_tests_properties(mpi_par_ranks_${ranks} PROPERTIES LABELS unit TIMEOUT 60
      ENVIRONMENT "${SHOCKFRAC_MPI_TEST_ENV}" PASS_REGULAR_EXPRESSION "par_ranks: OK on ${ranks} ranks")
  endforeach()
endif()
if(SHOCKFRAC_MPI)
  # The same fluid fields on 1 to 4 ranks as on one process (tests/mpi/compare_ranks.py).
  set(SHOCKFRAC_MPI_CASES ${CMAKE_CURRENT_SOURCE_DIR}/mpi/cases)
  foreach(geometry axi 3d)
    foreach(ranks 1 2 3 4)
      set(name mpi_fluid_${geometry}_ranks_${ranks})
      add_test(NAME ${name}
               COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/compare_ranks.py equal
                       $<TARGET_FILE:shockfrac_cli> ${SHOCKFRAC_MPI_CASES}/pulse_${geometry}.yaml
                       ${ranks} ${CMAKE_CURRENT_BINARY_DIR}/${name})
      set_tests_properties(${name} PROPERTIES LABELS regression TIMEOUT 120
                           ENVIRONMENT "${SHOCKFRAC_MPI_TEST_ENV}")
    endforeach()
  endforeach()
  # The partitioned solid (solid-only runs): the serial fields to the bit on 1 to 4 ranks.
  foreach(solid_case spall_axi pulse_3d)
    foreach(ranks 1 2 3 4)
      set(name mpi_solid_${solid_case}_ranks_${ranks})
      add_test(NAME ${name}
               COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/compare_solid_ranks.py
                       $<TARGET_FILE:shockfrac_cli> ${SHOCKFRAC_MPI_CASES}/solid_${solid_case}.yaml
                       ${ranks} ${CMAKE_CURRENT_BINARY_DIR}/${name}
                       $<$<STREQUAL:${solid_case},spall_axi>:--erodes>)
      set_tests_properties(${name} PROPERTIES LABELS regression TIMEOUT 180
                           ENVIRONMENT "${SHOCKFRAC_MPI_TEST_ENV}")
    endforeach()
  endforeach()
  # A sequence of two shots of the partitioned solid: the first erodes, the second inherits its
  # damage (physics.md 6.4) piece by piece.
  foreach(ranks 2 3)
    set(name mpi_solid_spall_axi_shots_ranks_${ranks})
    add_test(NAME ${name}
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/compare_solid_ranks.py
                     $<TARGET_FILE:shockfrac_cli> ${SHOCKFRAC_MPI_CASES}/solid_spall_axi.yaml
                     ${ranks} ${CMAKE_CURRENT_BINARY_DIR}/${name} --erodes shots.count=2)
    set_tests_properties(${name} PROPERTIES LABELS regression TIMEOUT 240
                         ENVIRONMENT "${SHOCKFRAC_MPI_TEST_ENV}")
  endforeach()
  # Checkpoints per rank (design.md 6): stopped and restarted equals the uninterrupted run.
  set(SHOCKFRAC_MPI_SHORT_axi "1 us")
  set(SHOCKFRAC_MPI_END_axi "2 us")
  set(SHOCKFRAC_MPI_SHORT_3d "0.5 us")
  set(SHOCKFRAC_MPI_END_3d "1 us")
  foreach(geometry axi 3d)
    foreach(ranks 2 3)
      set(name mpi_restart_${geometry}_ranks_${ranks})
      add_test(NAME ${name}
               COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/compare_ranks.py restart
                       $<TARGET_FILE:shockfrac_cli> ${SHOCKFRAC_MPI_CASES}/pulse_${geometry}.yaml
                       ${ranks} ${SHOCKFRAC_MPI_SHORT_${geometry}} ${SHOCKFRAC_MPI_END_${geometry}}
                       ${CMAKE_CURRENT_BINARY_DIR}/${name})
      set_tests_properties(${name} PROPERTIES LABELS regression TIMEOUT 180
                           ENVIRONMENT "${SHOCKFRAC_MPI_TEST_ENV}")
    endforeach()
  endforeach()
  # Checkpoints of cases with a solid (run/checkpoints.hpp): coupled with the solid partitioned
  # (the default of one shot), axisymmetric (validation-coarse at h = 0.3 mm, stopped after its
  # first erosion) and the 3D slice (h = 0.5 mm, stopped once the wave has reached the stone); the
  # axisymmetric case with the solid replicated (rank 0's file holds it); the partitioned solid
  # of a solid-only case; on 2 ranks.
  set(restart_coupled_axi_case ${PROJECT_SOURCE_DIR}/cases/validation-coarse.yaml)
  set(restart_coupled_axi_times "6.5 us" "7 us")
  set(restart_coupled_axi_set "solid.h=0.3 mm" "fluid.grid.h=0.3 mm" "output.every=1 us"
      "output.at=[6.5 us]")
  set(restart_coupled_3d_case ${PROJECT_SOURCE_DIR}/cases/validation-3d.yaml)
  set(restart_coupled_3d_times "3 us" "3.5 us")
  set(restart_coupled_3d_set "solid.h=0.5 mm" "fluid.grid.h=0.5 mm" "output.every=1 us")
  set(restart_coupled_axi_replicated_case ${restart_coupled_axi_case})
  set(restart_coupled_axi_replicated_times ${restart_coupled_axi_times})
  set(restart_coupled_axi_replicated_set ${restart_coupled_axi_set} "parallel.solid=replicated")
  set(restart_solid_axi_case ${SHOCKFRAC_MPI_CASES}/solid_spall_axi.yaml)
  set(restart_solid_axi_times "2 us" "4 us")
  set(restart_solid_axi_set)
  foreach(run coupled_axi coupled_axi_replicated coupled_3d solid_axi)
    set(name mpi_restart_${run}_ranks_2)
    add_test(NAME ${name}
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/compare_ranks.py restart
                     $<TARGET_FILE:shockfrac_cli> ${restart_${run}_case} 2 ${restart_${run}_times}
                     ${CMAKE_CURRENT_BINARY_DIR}/${name} ${restart_${run}_set})
    set_tests_properties(${name} PROPERTIES LABELS regression TIMEOUT 900
                         ENVIRONMENT "${SHOCKFRAC_MPI_TEST_ENV}")
  endforeach()
  # A coupled sequence of two shots (the first erodes), a checkpoint every 3.5 us of each:
  # restarted in shot 2.
  add_test(NAME mpi_restart_coupled_shots_ranks_2
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/compare_ranks.py shots
                   $<TARGET_FILE:shockfrac_cli> ${restart_coupled_axi_case} 2 "3.5 us"
                   ${CMAKE_CURRENT_BINARY_DIR}/mpi_restart_coupled_shots_ranks_2
                   "solid.h=0.3 mm" "fluid.grid.h=0.3 mm" "output.every=1 us" "output.at=[]"
                   "time.end=7 us" "shots.count=2")
  set_tests_properties(mpi_restart_coupled_shots_ranks_2 PROPERTIES LABELS regression TIMEOUT 900
                       ENVIRONMENT "${SHOCKFRAC_MPI_TEST_ENV}")
  # Coupled runs (the fluid in boxes, the solid partitioned): the serial run's first fracture,
  # eroded count and history, axisymmetric (validation-coarse at h = 0.2 mm) on 1 to 4 ranks, the
  # 3D slice (validation-3d at h = 0.5 mm) on 2 and 3, a sequence of two shots on 2 and 3 (the
  # second shot inherits the first's damage piece by piece) and on 2 with the solid replicated.
  # The serial run of each is a fixture the rank counts share.
  # One probe line through the water and the stone (p and sigma_1: the fluid's and the solid's
  # answers in one batch).
  set(axi_set "solid.h=0.2 mm" "fluid.grid.h=0.2 mm" "time.end=7 us" "output.every=7 us"
      "output.at=[]"
      "output.probes=[{name: axis, from: [-3 mm, 0.5 mm], to: [12 mm, 0.5 mm], n: 31, fields: [p, sigma1], every: 0.5 us}]")
  set(mpi_coupled_axi_case ${PROJECT_SOURCE_DIR}/cases/validation-coarse.yaml)
  set(mpi_coupled_axi_set ${axi_set})
  set(mpi_coupled_axi_ranks 1 2 3 4)
  set(mpi_coupled_3d_case ${PROJECT_SOURCE_DIR}/cases/validation-3d.yaml)
  set(mpi_coupled_3d_set "solid.h=0.5 mm" "fluid.grid.h=0.5 mm" "time.end=7.2 us"
      "output.every=8 us"
      "output.probes=[{name: axis, from: [-3 mm, 0.5 mm, 0.5 mm], to: [12 mm, 0.5 mm, 0.5 mm], n: 31, fields: [p, sigma1], every: 0.5 us}]")
  set(mpi_coupled_3d_ranks 2 3)
  set(mpi_coupled_shots_case ${mpi_coupled_axi_case})
  set(mpi_coupled_shots_set ${axi_set} "shots.count=2")
  set(mpi_coupled_shots_ranks 2 3)
  set(mpi_coupled_shots_replicated_case ${mpi_coupled_axi_case})
  set(mpi_coupled_shots_replicated_set ${mpi_coupled_shots_set} "parallel.solid=replicated")
  set(mpi_coupled_shots_replicated_ranks 2)
  foreach(run axi 3d shots shots_replicated)
    set(work ${CMAKE_CURRENT_BINARY_DIR}/mpi_coupled_${run})
    set(compare /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/compare_ranks.py coupled
                $<TARGET_FILE:shockfrac_cli> ${mpi_coupled_${run}_case})
    foreach(ranks 0 ${mpi_coupled_${run}_ranks})
      set(name mpi_coupled_${run}_ranks_${ranks})
      if(ranks EQUAL 0)
        set(name mpi_coupled_${run}_serial)
      endif()
      add_test(NAME ${name} COMMAND ${compare} ${ranks} ${work} ${mpi_coupled_${run}_set})
      set_tests_properties(${name} PROPERTIES LABELS regression TIMEOUT 900
                           ENVIRONMENT "${SHOCKFRAC_MPI_TEST_ENV}")
      if(ranks EQUAL 0)
        set_tests_properties(${name} PROPERTIES FIXTURES_SETUP mpi_coupled_${run})
      else()
        set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED mpi_coupled_${run})
      endif()
    endforeach()
  endforeach()
  add_test(NAME mpi_faults
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/compare_ranks.py faults
                   $<TARGET_FILE:shockfrac_cli> ${SHOCKFRAC_MPI_CASES}/fails_on_one_rank.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/mpi_faults)
  set_tests_properties(mpi_faults PROPERTIES LABELS regression TIMEOUT 180
                       ENVIRONMENT "${SHOCKFRAC_MPI_TEST_ENV}")
endif()
