# Debian's MuJoCo 2.2.2 package exports /usr/include/libqhull_r/, which exists only with
# libqhull-dev; MuJoCo's public headers need none of it, so drop the dangling path.
# Included after find_package(mujoco) by mog's build and by its installed package.
if(TARGET mujoco::mujoco)
  get_target_property(_mog_mujoco_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  if(_mog_mujoco_inc)
    list(FILTER _mog_mujoco_inc EXCLUDE REGEX "libqhull")
    set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mog_mujoco_inc}")
  endif()
  unset(_mog_mujoco_inc)
endif()
