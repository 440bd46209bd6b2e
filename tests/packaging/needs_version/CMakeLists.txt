# A host asking for isoquad WANT: the installed version file accepts the same major version only.
cmake_minimum_required(VERSION 3.20)
project(needs_version LANGUAGES NONE)
find_package(isoquad ${WANT} CONFIG REQUIRED)
message(STATUS "found isoquad ${isoquad_VERSION}")
