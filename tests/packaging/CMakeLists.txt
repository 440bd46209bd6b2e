# Packaging: `cmake --install` into prefixes inside the build tree, the runtime-only build, and
# samples/host_c built outside the tree against those prefixes (find_package and pkg-config).
set(PKG_OUT ${ISOQUAD_TEST_OUT}/packaging)
set(RT_OUT ${ISOQUAD_TEST_OUT}/runtime)  # twist.iqrom of runtime.make_test_roms
set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(host_args -DHOST_SRC=${CMAKE_SOURCE_DIR}/samples/host_c -DGENERATOR=${CMAKE_GENERATOR}
              -DCC=${CMAKE_C_COMPILER} -DROM=${RT_OUT}/twist.iqrom -DPARAMETER=twist)

# This build, installed whole (runtime, header, CLI, CMake package, pkg-config file).
add_test(NAME packaging.install
  COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DPREFIX=${PKG_OUT}/prefix
          -DVERSION=${PROJECT_VERSION} -DCLI=$<TARGET_EXISTS:isoquad> -P ${here}/install_prefix.cmake)
set_tests_properties(packaging.install PROPERTIES FIXTURES_SETUP packaging_prefix)

# The installed CLI writes the web viewer from the prefix's share/isoquad/viewer (when the
# `viewer` target exists: it needs emscripten).
if(ISOQUAD_HAVE_VIEWER AND TARGET isoquad)
  set_property(TEST packaging.install APPEND PROPERTY FIXTURES_REQUIRED viewer_files)
  add_test(NAME packaging.installed_view
    COMMAND ${CMAKE_COMMAND} -DPREFIX=${PKG_OUT}/prefix -DROM=${RT_OUT}/twist.iqrom -DWORK=${PKG_OUT}/view
            -P ${here}/installed_view.cmake)
  set_tests_properties(packaging.installed_view PROPERTIES FIXTURES_REQUIRED "packaging_prefix;runtime_roms")
endif()

# The runtime alone, built from scratch with no builder dependency, then installed.
add_test(NAME packaging.runtime_only_build
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_SOURCE_DIR} -DWORK=${PKG_OUT}/runtime_only
          -DGENERATOR=${CMAKE_GENERATOR} -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -P ${here}/runtime_only.cmake)
set_tests_properties(packaging.runtime_only_build PROPERTIES FIXTURES_SETUP packaging_runtime_only)
add_test(NAME packaging.runtime_only_install
  COMMAND ${CMAKE_COMMAND} -DBUILD=${PKG_OUT}/runtime_only -DPREFIX=${PKG_OUT}/runtime_prefix
          -DVERSION=${PROJECT_VERSION} -DCLI=OFF -P ${here}/install_prefix.cmake)
set_tests_properties(packaging.runtime_only_install PROPERTIES
  FIXTURES_REQUIRED packaging_runtime_only FIXTURES_SETUP packaging_runtime_prefix)

# The C host outside the tree: find_package (shared and static) on the whole install,
# pkg-config (through CMake, and on a plain compiler line) on the runtime-only one.
foreach(row "find_package:OFF:prefix:packaging_prefix" "find_package:ON:prefix:packaging_prefix"
            "pkg-config:OFF:runtime_prefix:packaging_runtime_prefix"
            "cc:OFF:runtime_prefix:packaging_runtime_prefix")
  string(REPLACE ":" ";" row "${row}")
  list(GET row 0 how)
  list(GET row 1 static)
  list(GET row 2 prefix)
  list(GET row 3 fixture)
  set(name host_c_${how})
  if(static)
    string(APPEND name _static)
  endif()
  string(REPLACE "-" "_" name "${name}")
  add_test(NAME packaging.${name}
    COMMAND ${CMAKE_COMMAND} ${host_args} -DWORK=${PKG_OUT}/${name} -DPREFIX=${PKG_OUT}/${prefix}
            -DHOW=${how} -DSTATIC=${static} -P ${here}/host_c.cmake)
  set_tests_properties(packaging.${name} PROPERTIES FIXTURES_REQUIRED "${fixture};runtime_roms")
endforeach()

# The version file: 1.x hosts accept this install, a host asking for the next major does not.
foreach(want 1.0 2.0)
  string(REPLACE "." "_" w ${want})
  add_test(NAME packaging.find_package_version_${w}
    COMMAND ${CMAKE_COMMAND} -S ${here}/needs_version -B ${PKG_OUT}/needs_version_${w}
            -DWANT=${want} -DCMAKE_PREFIX_PATH=${PKG_OUT}/prefix)
  set_tests_properties(packaging.find_package_version_${w} PROPERTIES FIXTURES_REQUIRED packaging_prefix)
endforeach()
set_tests_properties(packaging.find_package_version_1_0 PROPERTIES
  PASS_REGULAR_EXPRESSION "found isoquad ${PROJECT_VERSION}")
set_tests_properties(packaging.find_package_version_2_0 PROPERTIES
  PASS_REGULAR_EXPRESSION "requested version \"2.0\".*version: ${PROJECT_VERSION}")

# An ASan build's libraries need the sanitizer runtime in every host: not what a user installs.
get_property(pkg_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${pkg_tests} PROPERTIES LABELS nosan)
