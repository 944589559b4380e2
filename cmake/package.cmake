# The Debian package: `cpack -G DEB` in the build folder, or `make package` at the top (which
# also builds the VS Code extension). It installs under /usr in the layout of install.cmake:
# /usr/bin/culture finds /usr/share/culture beside it.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME culture)
set(CPACK_PACKAGE_VENDOR "The culture maintainers")
set(CPACK_PACKAGE_CONTACT "The culture maintainers") # no public address yet
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "language, compiler and runtime for privacy-aware argumentation dialogues")
set(CPACK_PACKAGE_DESCRIPTION
  "culture compiles cultures (rules and norms as arguments with verifiers) and plays the \
dialogues of the paper Agree to Disagree (Subjective Fairness in Privacy-Restricted \
Decentralised Conflict Resolution): an ICCMA 2023 solver, fairness studies with reports, \
a boat simulator, a REPL and a language server.")
set(CPACK_RESOURCE_FILE_LICENSE ${CMAKE_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT) # culture_VERSION_ARCH.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# dpkg-shlibdeps adds the shared libraries the binaries link (culture-mpi: Open MPI); the rest
# are what the commands run: report (matplotlib), export --format svg|png (Graphviz).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-matplotlib, graphviz")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "openmpi-bin, bash-completion")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "code")
include(CPack)
