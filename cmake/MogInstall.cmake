# Installs mog as a CMake package: headers, one static library per module, the mog CLI,
# the object library, and mogConfig.cmake so that another project writes
#
#   find_package(mog 0.1 REQUIRED)
#   target_link_libraries(app PRIVATE mog::mog)      # or single modules: mog::plan, mog::io
#
# Included once every module exists.

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(_mog_modules GLOBAL PROPERTY MOG_MODULES)

# mog::mog: every public module.
add_library(mog_all INTERFACE)
add_library(mog::mog ALIAS mog_all)
target_link_libraries(mog_all INTERFACE ${_mog_modules})
set_target_properties(mog_all PROPERTIES EXPORT_NAME mog)

set(MOG_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/mog CACHE STRING
    "Where the CMake package files go, relative to the install prefix")

install(TARGETS ${_mog_modules} mog_all EXPORT mogTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# the public modules' headers only (docs/architecture.md, "The public API").
get_property(_mog_header_dirs GLOBAL PROPERTY MOG_PUBLIC_HEADER_DIRS)
foreach(_dir IN LISTS _mog_header_dirs)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/mog/${_dir} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mog)
endforeach()
install(EXPORT mogTargets NAMESPACE mog:: DESTINATION ${MOG_INSTALL_CMAKEDIR} FILE mogTargets.cmake)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/mogConfig.cmake.in
  ${PROJECT_BINARY_DIR}/mogConfig.cmake INSTALL_DESTINATION ${MOG_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mogConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mogConfig.cmake ${PROJECT_BINARY_DIR}/mogConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/MogMujocoTarget.cmake ${PROJECT_SOURCE_DIR}/cmake/FindOpenCV.cmake
        DESTINATION ${MOG_INSTALL_CMAKEDIR})

install(TARGETS mog_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/objects DESTINATION ${CMAKE_INSTALL_DATADIR}/mog)

unset(_mog_modules)
unset(_mog_header_dirs)
