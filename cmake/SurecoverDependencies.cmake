# Purpose: the third-party packages the surecover libraries link, found the same way by the
# build (CMakeLists.txt) and by consumers: installed as surecoverDependencies.cmake and read
# by surecoverConfig.cmake with SURECOVER_DEPENDENCIES_FOR_CONSUMER set. In the build a
# missing package is fatal; for a consumer it makes find_package(surecover) fail, naming it.
# Keep it equal to what each library links (docs/ARCHITECTURE.md). Beside each dependency,
# the Debian 12 package that provides it: SURECOVER_DEBIAN_DEV_DEPENDS, the Depends of the
# surecover-dev package (cmake/SurecoverPackaging.cmake).
if(SURECOVER_DEPENDENCIES_FOR_CONSUMER)
  include(CMakeFindDependencyMacro)
  macro(surecover_dependency)
    find_dependency(${ARGN})
  endmacro()
else()
  macro(surecover_dependency)
    find_package(${ARGN} REQUIRED)
  endmacro()
endif()

# pkg-config modules as the imported target PkgConfig::<prefix>.
macro(surecover_pkg_config_dependency prefix)
  if(SURECOVER_DEPENDENCIES_FOR_CONSUMER)
    pkg_check_modules(${prefix} QUIET IMPORTED_TARGET ${ARGN})
    if(NOT ${prefix}_FOUND)
      set(surecover_NOT_FOUND_MESSAGE "surecover needs the pkg-config modules: ${ARGN}")
      set(surecover_FOUND FALSE)
      return()
    endif()
  else()
    pkg_check_modules(${prefix} REQUIRED IMPORTED_TARGET ${ARGN})
  endif()
endmacro()

# The build lists the Debian packages; a consumer does not need them.
set(SURECOVER_DEBIAN_DEV_DEPENDS "")
macro(surecover_debian_dev_depends)
  if(NOT SURECOVER_DEPENDENCIES_FOR_CONSUMER)
    list(APPEND SURECOVER_DEBIAN_DEV_DEPENDS ${ARGN})
  endif()
endmacro()

# surecover_planner (public: Eigen, Boost.Geometry headers, threads; private: Clipper)
surecover_dependency(Boost 1.74)
surecover_dependency(Eigen3 3.4 NO_MODULE)
surecover_dependency(Threads)
surecover_dependency(PkgConfig)
surecover_pkg_config_dependency(POLYCLIPPING polyclipping)
# (private: LEMON 1.3, the tour router's min-cost flow, shortest paths and Euler circuits;
# its package config gives variables only, made here into the imported target lemon::lemon)
surecover_dependency(lemon CONFIG)
if(NOT TARGET lemon::lemon)
  add_library(lemon::lemon STATIC IMPORTED)
  set_target_properties(lemon::lemon PROPERTIES IMPORTED_LOCATION "${LEMON_LIBRARY}"
                                                INTERFACE_INCLUDE_DIRECTORIES "${LEMON_INCLUDE_DIRS}")
endif()
surecover_debian_dev_depends("libboost-dev (>= 1.74)" "libeigen3-dev (>= 3.4)" "pkg-config" "libpolyclipping-dev"
                             "liblemon-dev")
# surecover_io (public: nlohmann-json; private: yaml-cpp, libpng, libnetpbm)
surecover_dependency(nlohmann_json 3.10)
surecover_dependency(yaml-cpp)
if(NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp ALIAS yaml-cpp)   # yaml-cpp 0.7 exports only `yaml-cpp`
endif()
surecover_dependency(PNG)
surecover_pkg_config_dependency(NETPBM netpbm)
surecover_debian_dev_depends("nlohmann-json3-dev (>= 3.10)" "libyaml-cpp-dev" "libpng-dev" "libnetpbm-dev")
# surecover_batch, surecover_reports (private: OpenSSL's libcrypto for SHA-256, base64)
surecover_dependency(OpenSSL)
surecover_debian_dev_depends("libssl-dev")
# surecover_render (private: Cairo, OSMesa, FreeType, libpng; the figure font at run time)
surecover_dependency(Freetype)
surecover_pkg_config_dependency(CAIRO cairo cairo-ft cairo-png cairo-svg cairo-pdf)
surecover_pkg_config_dependency(OSMESA osmesa)
surecover_debian_dev_depends("libfreetype-dev" "libcairo2-dev" "libosmesa6-dev" "fonts-dejavu-core")
