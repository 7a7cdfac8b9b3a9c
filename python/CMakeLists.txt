# The Python module mog: pybind11 bindings over the library (python/src), the package's
# Python side (python/mog: __init__.py, type stubs), pytest tests (python/tests).
#
# The package is assembled in <build>/python/mog, so PYTHONPATH=<build>/python imports
# the build tree; `cmake --install` puts it into the interpreter's dist-packages under
# the install prefix (MOG_PYTHON_INSTALL_DIR).

find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(MOG_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/mog)

# NO_EXTRAS: no link-time optimisation (the libraries are not built for it; it only made
# the link slower), stripped in Release below.
pybind11_add_module(mog_python MODULE NO_EXTRAS
  src/module.cpp
  src/py_json.cpp
  src/bind_errors.cpp
  src/bind_scene.cpp
  src/bind_results.cpp
  src/bind_planning.cpp
  src/bind_picking.cpp
  src/bind_camera.cpp
  src/bind_perception.cpp
  src/bind_robot.cpp)
set_target_properties(mog_python PROPERTIES OUTPUT_NAME _mog LIBRARY_OUTPUT_DIRECTORY ${MOG_PYTHON_PACKAGE_DIR})
target_link_libraries(mog_python PRIVATE mog::io mog::plan mog::pick mog::viz mog::experiments mog::perception)
target_compile_definitions(mog_python PRIVATE MOG_VERSION="${PROJECT_VERSION}")
mog_warnings(mog_python)
if(CMAKE_BUILD_TYPE MATCHES "^(Release|MinSizeRel)$")
  pybind11_strip(mog_python)
endif()

# the pure-Python part of the package, next to the extension.
set(_mog_python_files __init__.py __init__.pyi py.typed)
foreach(f IN LISTS _mog_python_files)
  configure_file(mog/${f} ${MOG_PYTHON_PACKAGE_DIR}/${f} COPYONLY)
endforeach()

# where the package goes under the install prefix: the interpreter's own layout, e.g.
# lib/python3.11/dist-packages on Debian (on sys.path for the prefixes /usr/local and /usr).
if(NOT DEFINED MOG_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c [=[
import os, sys, sysconfig
p = sysconfig.get_path("platlib")
for base in (sys.prefix + "/local", sys.prefix, sys.base_prefix):
    if p.startswith(base + "/"):
        print(os.path.relpath(p, base))
        break
else:
    print("lib/python%d.%d/site-packages" % sys.version_info[:2])
]=]
    OUTPUT_VARIABLE _mog_pydir OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
  set(MOG_PYTHON_INSTALL_DIR ${_mog_pydir} CACHE STRING
      "Where the Python package mog is installed, relative to the install prefix")
endif()
install(TARGETS mog_python LIBRARY DESTINATION ${MOG_PYTHON_INSTALL_DIR}/mog)
list(TRANSFORM _mog_python_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/mog/)
install(FILES ${_mog_python_files} DESTINATION ${MOG_PYTHON_INSTALL_DIR}/mog)

if(MOG_BUILD_TESTS)
  # one ctest entry per pytest file, with Debian's interpreter and the build tree's package.
  file(GLOB _mog_pytests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(t IN LISTS _mog_pytests)
    get_filename_component(name ${t} NAME_WE)
    add_test(NAME python_${name}
             COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1
                     MPLBACKEND=Agg MOG_CLI=$<TARGET_FILE:mog_cli> MOG_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                     ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(python_${name} PROPERTIES LABELS python TIMEOUT 300)
  endforeach()
endif()
