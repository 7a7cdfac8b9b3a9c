# FindOpenCV: OpenCV 4 from Debian's per-module packages (libopencv-core-dev,
# libopencv-imgproc-dev, libopencv-imgcodecs-dev, libopencv-calib3d-dev), which ship the
# headers and libraries but not OpenCV's CMake package (only the libopencv-dev
# metapackage, which pulls in every OpenCV module, has it).
#
# Uses OpenCV's own package when one is installed. Otherwise finds the library of each
# requested component and defines the imported targets OpenCV's package defines
# (opencv_core, opencv_imgproc, ...), OpenCV_VERSION, OpenCV_INCLUDE_DIRS and OpenCV_LIBS.

find_package(OpenCV ${OpenCV_FIND_VERSION} CONFIG QUIET COMPONENTS ${OpenCV_FIND_COMPONENTS})
if(OpenCV_FOUND)
  return()
endif()

find_path(OpenCV_INCLUDE_DIR opencv2/core/version.hpp PATH_SUFFIXES opencv4)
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
