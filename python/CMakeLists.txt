# The Python package python/shockfrac (docs/user-guide.md, "Python access"): copied to
# <build>/share/shockfrac/python beside the scripts (which find it at ../python), installed to
# share/shockfrac/python; its pytest tests (python/tests) run from ctest.
file(GLOB SHOCKFRAC_PYTHON_PACKAGE CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shockfrac/*.py)
set(SHOCKFRAC_PYTHON_COPY ${CMAKE_BINARY_DIR}/share/shockfrac/python/shockfrac)
add_custom_command(OUTPUT ${SHOCKFRAC_PYTHON_COPY}/.copied
  COMMAND ${CMAKE_COMMAND} -E make_directory ${SHOCKFRAC_PYTHON_COPY}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${SHOCKFRAC_PYTHON_PACKAGE} ${SHOCKFRAC_PYTHON_COPY}
  COMMAND ${CMAKE_COMMAND} -E touch ${SHOCKFRAC_PYTHON_COPY}/.copied
  DEPENDS ${SHOCKFRAC_PYTHON_PACKAGE})
add_custom_target(shockfrac_python ALL DEPENDS ${SHOCKFRAC_PYTHON_COPY}/.copied)
install(FILES ${SHOCKFRAC_PYTHON_PACKAGE} DESTINATION share/shockfrac/python/shockfrac)

if(SHOCKFRAC_BUILD_TESTS)
  add_test(NAME python_package
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_package PROPERTIES LABELS regression ENVIRONMENT
    "SHOCKFRAC_BINARY=$<TARGET_FILE:shockfrac_cli>;OMP_NUM_THREADS=1;PYTHONDONTWRITEBYTECODE=1")
endif()
