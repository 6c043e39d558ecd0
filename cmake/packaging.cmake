# The Debian package (cpack -G DEB in the build folder, or scripts/make-deb.sh): everything
# `cmake --install` puts, under /usr — the command line, the man page and the bash completion,
# the libraries with their CMake package (find_package(gyrobench)), the headers, and the Python
# module where Debian's python3 reads it (/usr/lib/python3/dist-packages).  Depends is what
# dpkg-shlibdeps finds the program and the module linked against; the libraries' headers a
# program of its own builds with are Recommends.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME gyrobench)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "The gyrobench authors")
set(CPACK_PACKAGE_CONTACT "The gyrobench authors")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "verify and benchmark ODE integrators on the theory of gyroscopic verticals")
set(CPACK_PACKAGE_DESCRIPTION
    "Every model and claim of Roitenberg (1943) and Merkin (1963) as a case with a reference, every solver\nrun against it under calibrated rules, and the report.")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # gyrobench_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
if(GYRO_PYTHON)  # the module is built for one Python minor version, and reads NumPy's arrays
  math(EXPR _gyro_next_minor "${Python3_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_PACKAGE_DEPENDS
      "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${_gyro_next_minor}), python3-numpy")
endif()
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
    "libeigen3-dev, libboost-dev, nlohmann-json3-dev, libfmt-dev, libcli11-dev, libtomlplusplus-dev, libgeographiclib-dev, libpugixml-dev, gnuplot-nox")
include(CPack)
