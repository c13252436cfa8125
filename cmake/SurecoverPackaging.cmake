# Purpose: `cpack -G DEB` (run in the build directory): two Debian packages from the install
# components of cmake/SurecoverInstall.cmake:
#   surecover      the command and the Python module; Depends from dpkg-shlibdeps (the
#                  shared libraries they load) plus the figure font, python3 and numpy
#   surecover-dev  the static libraries, public headers and CMake package; Depends: the
#                  -dev packages find_package(surecover) needs (SURECOVER_DEBIAN_DEV_DEPENDS,
#                  cmake/SurecoverDependencies.cmake)
# Installed under /usr; tests/install checks both packages.
set(SURECOVER_PACKAGE_CONTACT "surecover maintainers" CACHE STRING
    "Maintainer field of the Debian packages: name and e-mail address of whoever publishes them")

set(CPACK_PACKAGE_NAME surecover)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "${SURECOVER_PACKAGE_CONTACT}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "guaranteed coverage plans for a blind robot with a noisy compass")
set(CPACK_PACKAGE_DESCRIPTION
    "Plans a sequence of headings that covers a region of a known polygonal map whatever the compass \
errors, for a disk robot that can only turn and drive until it bumps into something (Lewis, \
Feshbach and O'Kane, IROS 2018).")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_COMPONENTS_ALL runtime development)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # NAME_VERSION_ARCH.deb

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME surecover)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION science)
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION "${CPACK_PACKAGE_DESCRIPTION} This package: the surecover command and the Python module.")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
# Not shared libraries, so dpkg-shlibdeps cannot see them: the font the figures are drawn
# with (render/), and the interpreter and numpy the module was built for.
set(surecover_runtime_depends "fonts-dejavu-core")
if(SURECOVER_PYTHON)
  math(EXPR surecover_next_python_minor "${Python_VERSION_MINOR} + 1")
  list(APPEND surecover_runtime_depends
       "python3 (>= ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR})"
       "python3 (<< ${Python_VERSION_MAJOR}.${surecover_next_python_minor})" "python3-numpy")
endif()
list(JOIN surecover_runtime_depends ", " CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS)

set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME surecover-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_COMPONENT_DEVELOPMENT_DESCRIPTION
    "${CPACK_PACKAGE_DESCRIPTION} This package: the static libraries, their headers and the CMake package.")
list(JOIN SURECOVER_DEBIAN_DEV_DEPENDS ", " CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS)

include(CPack)
