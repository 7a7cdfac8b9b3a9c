<<<<<<< HEAD
# FindOpenCV: OpenCV 4 from Debian's per-module packages (libopencv-core-dev,
# libopencv-imgproc-dev, libopencv-imgcodecs-dev, libopencv-calib3d-dev), which ship the
# headers and libraries but not OpenCV's CMake package (only the libopencv-dev
# metapackage, which pulls in every OpenCV module, has it).
#
# Uses OpenCV's own package when one is installed. Otherwise finds the library of each
# requested component and defines the imported targets OpenCV's package defines
# (opencv_core, opencv_imgproc, ...), OpenCV_VERSION, OpenCV_INCLUDE_DIRS and OpenCV_LIBS.

find_package(OpenCV ${OpenCV_FIND_VERSION} CONFIG QUIET COMPONENTS ${OpenCV_FIND_COMPONENTS})
=======
# Finds OpenCV 4's libraries from Debian's per-module -dev packages
# (libopencv-core-dev, libopencv-imgproc-dev, ...), which ship headers and libraries but
# no OpenCVConfig.cmake (only the libopencv-dev metapackage does, and it pulls in every
# module). OpenCV's own config is used when it is installed.
#
#   find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
#
# sets OpenCV_FOUND, OpenCV_VERSION, OpenCV_INCLUDE_DIRS and OpenCV_LIBS (absolute paths
# of the libraries, so that mog's exported static targets link for installed consumers).

find_package(OpenCV ${OpenCV_FIND_VERSION} QUIET CONFIG COMPONENTS ${OpenCV_FIND_COMPONENTS})
>>>>>>> perception
if(OpenCV_FOUND)
  return()
endif()

find_path(OpenCV_INCLUDE_DIR opencv2/core/version.hpp PATH_SUFFIXES opencv4)
<<<<<<< HEAD
if(OpenCV_INCLUDE_DIR)
  file(STRINGS ${OpenCV_INCLUDE_DIR}/opencv2/core/version.hpp _mog_cv_version
       REGEX "^#define CV_VERSION_(MAJOR|MINOR|REVISION) +[0-9]+")
  foreach(part MAJOR MINOR REVISION)
    string(REGEX REPLACE ".*#define CV_VERSION_${part} +([0-9]+).*" "\\1" OpenCV_VERSION_${part} "${_mog_cv_version}")
  endforeach()
  set(OpenCV_VERSION ${OpenCV_VERSION_MAJOR}.${OpenCV_VERSION_MINOR}.${OpenCV_VERSION_REVISION})
  unset(_mog_cv_version)
endif()

set(OpenCV_LIBS)
foreach(c IN LISTS OpenCV_FIND_COMPONENTS)
  find_library(OpenCV_${c}_LIBRARY opencv_${c})
  if(OpenCV_${c}_LIBRARY AND OpenCV_INCLUDE_DIR)
    set(OpenCV_${c}_FOUND TRUE)
    if(NOT TARGET opencv_${c})
      add_library(opencv_${c} UNKNOWN IMPORTED)
      set_target_properties(opencv_${c} PROPERTIES IMPORTED_LOCATION ${OpenCV_${c}_LIBRARY}
                            INTERFACE_INCLUDE_DIRECTORIES ${OpenCV_INCLUDE_DIR})
    endif()
    list(APPEND OpenCV_LIBS opencv_${c})
  else()
    set(OpenCV_${c}_FOUND FALSE)
  endif()
endforeach()
set(OpenCV_INCLUDE_DIRS ${OpenCV_INCLUDE_DIR})

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OpenCV REQUIRED_VARS OpenCV_INCLUDE_DIR VERSION_VAR OpenCV_VERSION HANDLE_COMPONENTS)
mark_as_advanced(OpenCV_INCLUDE_DIR)
=======
set(OpenCV_LIBS "")
set(_mog_cv_missing "")
foreach(_c IN LISTS OpenCV_FIND_COMPONENTS)
  find_library(OpenCV_${_c}_LIBRARY opencv_${_c})
  if(OpenCV_${_c}_LIBRARY)
    list(APPEND OpenCV_LIBS ${OpenCV_${_c}_LIBRARY})
    set(OpenCV_${_c}_FOUND TRUE)
  else()
    list(APPEND _mog_cv_missing ${_c})
  endif()
endforeach()

if(OpenCV_INCLUDE_DIR AND EXISTS ${OpenCV_INCLUDE_DIR}/opencv2/core/version.hpp)
  file(STRINGS ${OpenCV_INCLUDE_DIR}/opencv2/core/version.hpp _mog_cv_ver REGEX "#define CV_VERSION_(MAJOR|MINOR|REVISION) ")
  foreach(_part MAJOR MINOR REVISION)
    string(REGEX REPLACE ".*#define CV_VERSION_${_part} +([0-9]+).*" "\\1" _v_${_part} "${_mog_cv_ver}")
  endforeach()
  set(OpenCV_VERSION ${_v_MAJOR}.${_v_MINOR}.${_v_REVISION})
endif()
set(OpenCV_INCLUDE_DIRS ${OpenCV_INCLUDE_DIR})

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OpenCV
  REQUIRED_VARS OpenCV_INCLUDE_DIR OpenCV_LIBS
  VERSION_VAR OpenCV_VERSION
  HANDLE_COMPONENTS
  REASON_FAILURE_MESSAGE "missing OpenCV modules: ${_mog_cv_missing} (Debian: libopencv-<module>-dev)")
mark_as_advanced(OpenCV_INCLUDE_DIR)
unset(_mog_cv_missing)
unset(_mog_cv_ver)
>>>>>>> perception
