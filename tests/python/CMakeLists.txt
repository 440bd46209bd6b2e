# The Python package (python/) over the runtime: its pytest suite from the checkout and from
# an offline pip install into a venv, and samples/python/sweep.py. Debian's python (numpy,
# matplotlib, pytest, venv): a pyenv python first on PATH lacks them.
find_program(ISOQUAD_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT ISOQUAD_DEBIAN_PYTHON OR NOT TARGET isoquad_runtime)
  message(STATUS "tests/python: /usr/bin/python3 or the runtime missing, Python tests disabled")
  return()
endif()
set(PY_OUT ${ISOQUAD_TEST_OUT}/python)
set(rom_env ISOQUAD_TEST_ROMS=${ISOQUAD_TEST_OUT}/runtime ISOQUAD_UNITS_ROM=${ISOQUAD_TEST_OUT}/rom_cli/train.iqrom)
set(fixtures "runtime_roms;rom_cli;rom_cli_train")

add_test(NAME python.pytest
  COMMAND ${ISOQUAD_DEBIAN_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/python/tests)
set_tests_properties(python.pytest PROPERTIES FIXTURES_REQUIRED "${fixtures}" LABELS nosan
  ENVIRONMENT "PYTHONPATH=${CMAKE_SOURCE_DIR}/python;ISOQUAD_LIBRARY=$<TARGET_FILE:isoquad_runtime>;PYTHONDONTWRITEBYTECODE=1;${rom_env}")

add_test(NAME python.pip_install_offline
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/pip_install.sh ${ISOQUAD_DEBIAN_PYTHON} ${CMAKE_SOURCE_DIR}/python
          ${PY_OUT}/pip $<TARGET_FILE:isoquad_runtime>)
set_tests_properties(python.pip_install_offline PROPERTIES FIXTURES_REQUIRED "${fixtures}" LABELS nosan
  ENVIRONMENT "${rom_env}" PASS_REGULAR_EXPRESSION "installed package loads .*[0-9]+ passed")

# The sample: a sweep of one parameter of the units fixture ROM, plotted to a PNG.
add_test(NAME python.sample_sweep
  COMMAND ${ISOQUAD_DEBIAN_PYTHON} ${CMAKE_SOURCE_DIR}/samples/python/sweep.py ${ISOQUAD_TEST_OUT}/rom_cli/train.iqrom
          --parameter height --steps 7 --out ${PY_OUT}/sweep_height.png)
set_tests_properties(python.sample_sweep PROPERTIES FIXTURES_REQUIRED "${fixtures}" LABELS nosan
  ENVIRONMENT "PYTHONPATH=${CMAKE_SOURCE_DIR}/python;ISOQUAD_LIBRARY=$<TARGET_FILE:isoquad_runtime>;PYTHONDONTWRITEBYTECODE=1"
  PASS_REGULAR_EXPRESSION "height \\[mm\\] from 0\\.[0-9]+ to 0\\.[0-9]+ mm: .*wrote .*sweep_height.png \\([0-9]+ x [0-9]+ px\\)")
