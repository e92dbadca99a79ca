cmake_minimum_required(VERSION 3.25)
project(blobtex VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BLOBTEX_BUILD_TESTS "Build the GoogleTest suite" ON)
option(BLOBTEX_WERROR "Treat warnings as errors" OFF)
option(BLOBTEX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BLOBTEX_FUZZ "Build the libFuzzer harnesses of tests/fuzz (Clang; ASan and UBSan)" OFF)
set(python_default ON)
if(BLOBTEX_SANITIZE OR BLOBTEX_FUZZ)
  set(python_default OFF)  # an extension module under ASan needs the runtime preloaded
endif()
option(BLOBTEX_PYTHON "Build the Python module (python/) when pybind11 is found" ${python_default})
if(BLOBTEX_PYTHON)
  # Debian's python3, not whatever `python3` comes first on PATH (a pyenv shim, say): the
  # module's ABI is that interpreter's, and Debian's NumPy is installed for it.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND)
    # The libraries go into a shared module, so every object is position-independent; and
    # calls within them are not interposable (ELF's default would cost inlining; the module
    # also binds its functions to its own copies, python/CMakeLists.txt).
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      add_compile_options(-fno-semantic-interposition)
    endif()
  else()
    message(STATUS "pybind11 not found: the Python module is not built")
  endif()
endif()

find_package(glm REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)  # blobtex serve
# Debian's OpenVDB ships its find module (and those of its dependencies) in its own folder.
list(APPEND CMAKE_MODULE_PATH /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB)
find_package(OpenVDB REQUIRED)
find_package(TinyGLTF REQUIRED)

# Warning flags shared by every target of ours.
add_library(blobtex_warnings INTERFACE)
target_compile_options(blobtex_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
# g++ 12 reports -Wrestrict falsely on `"literal" + std::string` at -O2 and above (GCC bug 105329,
# fixed in 13); the warning stays on for every other compiler.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(blobtex_warnings INTERFACE -Wno-restrict)
endif()
if(BLOBTEX_WERROR)
  target_compile_options(blobtex_warnings INTERFACE -Werror)
endif()
if(BLOBTEX_SANITIZE)
  target_compile_options(blobtex_warnings INTERFACE -fsanitize=address,undefined
                                                    -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(blobtex_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(BLOBTEX_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BLOBTEX_FUZZ needs Clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Every library object carries the fuzzer's coverage counters; the harnesses link libFuzzer.
  target_compile_options(blobtex_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                    -fno-omit-frame-pointer -fno-sanitize-recover=all
      -fsanitize-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/sanitizer-ignorelist.txt)
  target_link_options(blobtex_warnings INTERFACE -fsanitize=address,undefined)
endif()

# One library per module, each linked only to the module below it, so that a call upwards
# does not link (scripts/check-layers.sh also rejects the include):
#   core ← math ← field ← skeleton ← blobtree ← attrib ← scene ← render | plot | bench | mesh | query ← io ← serve ← cli
# blobtex_<module>(NAME BELOW [PRIVATE deps...]) builds src/NAME/*.cpp without the tests.
function(blobtex_module name below)
  file(GLOB sources CONFIGURE_DEPENDS src/${name}/*.cpp)
  list(FILTER sources EXCLUDE REGEX "_test\\.cpp$")
  add_library(blobtex_${name} STATIC ${sources} ${BLOBTEX_MODULE_EXTRA_SOURCES})
  target_include_directories(blobtex_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(blobtex_${name} PUBLIC ${below} blobtex_warnings PRIVATE ${ARGN})
endfunction()

blobtex_module(core glm::glm)
blobtex_module(math blobtex_core TBB::tbb)
blobtex_module(field blobtex_math)
blobtex_module(skeleton blobtex_field)
blobtex_module(blobtree blobtex_skeleton)
# Lets GCC vectorise the point batches' comparisons (the file's header says why).
set_source_files_properties(src/blobtree/point_batch.cpp PROPERTIES COMPILE_OPTIONS
                            -fno-trapping-math)
blobtex_module(attrib blobtex_blobtree PkgConfig::STB)  # stb_perlin: noise textures
blobtex_module(scene blobtex_attrib)
blobtex_module(render blobtex_scene TBB::tbb)
blobtex_module(plot blobtex_scene)
blobtex_module(bench blobtex_scene)
blobtex_module(mesh blobtex_scene TBB::tbb ${CMAKE_DL_LIBS})
# OpenVDB only in a plugin that meshing loads on first use (include/blobtex/mesh/lattice_volume.h
# says why: its load-time binding cost every command ~75 ms).
add_library(blobtex_openvdb MODULE src/mesh/openvdb/volume_to_mesh_plugin.cpp)
target_include_directories(blobtex_openvdb PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(blobtex_openvdb PRIVATE OpenVDB::openvdb blobtex_warnings)
set_target_properties(blobtex_openvdb PROPERTIES PREFIX lib)
target_compile_definitions(blobtex_mesh PRIVATE
                           BLOBTEX_PLUGIN_DIR="$<TARGET_FILE_DIR:blobtex_openvdb>")
add_dependencies(blobtex_mesh blobtex_openvdb)
blobtex_module(query blobtex_scene TBB::tbb nlohmann_json::nlohmann_json)
include(cmake/EmbedFiles.cmake)
# The example textures, and the live explorer's page (served by serve).
file(GLOB BLOBTEX_EMBEDDED CONFIGURE_DEPENDS examples/textures/*.png web/explorer/*)
blobtex_embed_files(${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_files.cpp ${BLOBTEX_EMBEDDED})
set(BLOBTEX_MODULE_EXTRA_SOURCES ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_files.cpp)
blobtex_module(io "blobtex_render;blobtex_plot;blobtex_bench;blobtex_mesh;blobtex_query" yaml-cpp PkgConfig::STB
               OpenEXR::OpenEXR TinyGLTF::TinyGLTF)
unset(BLOBTEX_MODULE_EXTRA_SOURCES)
blobtex_module(serve blobtex_io PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
# The whole library.
add_library(blobtex INTERFACE)
add_library(blobtex::blobtex ALIAS blobtex)
target_link_libraries(blobtex INTERFACE blobtex_serve)

# scripts/fuzz.sh builds and runs these.
if(BLOBTEX_FUZZ)
  foreach(harness scene_parser scene_pipeline readers)
    add_executable(fuzz_${harness} tests/fuzz/${harness}_fuzz.cpp)
    target_link_libraries(fuzz_${harness} PRIVATE blobtex)
    target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

if(BLOBTEX_PYTHON AND pybind11_FOUND)
  add_subdirectory(python)
endif()

file(GLOB BLOBTEX_CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
add_executable(blobtex_cli ${BLOBTEX_CLI_SOURCES})
set_target_properties(blobtex_cli PROPERTIES OUTPUT_NAME blobtex)
target_link_libraries(blobtex_cli PRIVATE blobtex CLI11::CLI11 nlohmann_json::nlohmann_json)

if(BLOBTEX_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB_RECURSE BLOBTEX_TEST_SOURCES CONFIGURE_DEPENDS src/*_test.cpp tests/*.cpp)
  list(FILTER BLOBTEX_TEST_SOURCES EXCLUDE REGEX "/tests/fuzz/")  # libFuzzer harnesses
  add_executable(blobtex_tests ${BLOBTEX_TEST_SOURCES})
  target_include_directories(blobtex_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  target_link_libraries(blobtex_tests PRIVATE blobtex GTest::gtest_main nlohmann_json::nlohmann_json
                                              PkgConfig::STB OpenEXR::OpenEXR TinyGLTF::TinyGLTF
                                              PkgConfig::HTTPLIB)
  target_compile_definitions(blobtex_tests PRIVATE
    BLOBTEX_CLI_PATH="$<TARGET_FILE:blobtex_cli>"
    BLOBTEX_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(blobtex_tests blobtex_cli)
  gtest_discover_tests(blobtex_tests DISCOVERY_TIMEOUT 60)
endif()
