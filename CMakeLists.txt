cmake_minimum_required(VERSION 3.25)
project(dogwalk VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DOGWALK_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DOGWALK_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(DOGWALK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DOGWALK_FUZZ "Build libFuzzer targets (needs clang)" OFF)

# No -ffast-math anywhere: frames must be byte-identical across runs and thread counts.
add_compile_options(-Wall -Wextra -Wpedantic)
if(DOGWALK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(fmt REQUIRED)

# Fuzzing build (scripts/fuzz.sh): only the libFuzzer targets, from the input
# stages they exercise (no OpenImageIO, TBB, CLI or tests), so it configures and
# builds fast with clang. Everything is instrumented with ASan and UBSan.
if(DOGWALK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DOGWALK_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Line tables only (-gline-tables-only): enough for a report's stack, and faster to build.
  set(_fuzz_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
                  -gline-tables-only)
  file(GLOB DOGWALK_FUZZ_LIB_SOURCES CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/src/dogwalk/common/*.cpp
    ${PROJECT_SOURCE_DIR}/src/dogwalk/script/*.cpp
    ${PROJECT_SOURCE_DIR}/src/dogwalk/dog/*.cpp
    ${PROJECT_SOURCE_DIR}/src/dogwalk/gait/*.cpp
    ${PROJECT_SOURCE_DIR}/src/dogwalk/skeleton/*.cpp
    ${PROJECT_SOURCE_DIR}/src/dogwalk/motion/*.cpp)
  list(FILTER DOGWALK_FUZZ_LIB_SOURCES EXCLUDE REGEX "(_test|_bench|_fuzz)\\.cpp$")
  add_library(dogwalk_fuzz_core STATIC ${DOGWALK_FUZZ_LIB_SOURCES})
  target_include_directories(dogwalk_fuzz_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(dogwalk_fuzz_core PUBLIC
    DOGWALK_VERSION="${PROJECT_VERSION}"
    DOGWALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(dogwalk_fuzz_core PUBLIC ${_fuzz_flags} -fsanitize=fuzzer-no-link)
  target_link_options(dogwalk_fuzz_core PUBLIC -fsanitize=address,undefined)
  target_link_libraries(dogwalk_fuzz_core PUBLIC fmt::fmt)
  file(GLOB DOGWALK_FUZZ_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/fuzz/*_fuzz.cpp)
  foreach(src ${DOGWALK_FUZZ_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE dogwalk_fuzz_core)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
  return()
endif()

find_package(CLI11 CONFIG REQUIRED)
find_package(TBB REQUIRED)
find_package(Threads REQUIRED)
# The frames: EXR through OpenEXR, PNG through libdeflate (own chunks), the
# HUD through FreeType. OpenImageIO only in the dogwalk-oiio module below.
find_package(OpenEXR CONFIG REQUIRED)
find_package(Freetype REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(DOGWALK_LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
# glTF export (src/dogwalk/output/gltf_writer.cpp): Debian's libtinygltf-dev,
# compiled into that one file without its image support, over nlohmann-json.
find_package(nlohmann_json 3 REQUIRED)
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)

# The pipeline: every .cpp under src/dogwalk except tests, benchmarks and
# fuzzers, and except what needs OpenImageIO (DOGWALK_OIIO_SOURCES).
file(GLOB_RECURSE DOGWALK_LIB_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/dogwalk/*.cpp)
list(FILTER DOGWALK_LIB_SOURCES EXCLUDE REGEX "(_test|_bench|_fuzz)\\.cpp$")
set(DOGWALK_OIIO_SOURCES ${PROJECT_SOURCE_DIR}/src/dogwalk/output/footfall_diagram.cpp)
list(REMOVE_ITEM DOGWALK_LIB_SOURCES ${DOGWALK_OIIO_SOURCES}
     ${PROJECT_SOURCE_DIR}/src/dogwalk/output/oiio_module.cpp)
add_library(dogwalk_core STATIC ${DOGWALK_LIB_SOURCES})
target_include_directories(dogwalk_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(dogwalk_core PUBLIC
  DOGWALK_VERSION="${PROJECT_VERSION}"
  DOGWALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(dogwalk_core
  PUBLIC fmt::fmt Threads::Threads
  PRIVATE TBB::tbb OpenEXR::OpenEXR Freetype::Freetype PkgConfig::DOGWALK_LIBDEFLATE ${CMAKE_DL_LIBS}
          nlohmann_json::nlohmann_json)
target_include_directories(dogwalk_core SYSTEM PRIVATE ${TINYGLTF_INCLUDE_DIR})

# OpenImageIO, behind a module loaded only when used (output/image_module.h):
# Debian's brings about 260 shared libraries, which made every start-up of
# dogwalk take 0.12-0.3 s before this (docs/performance.md, "Start-up").
find_package(OpenImageIO CONFIG REQUIRED)
# Debian 12's OpenImageIO config lists /usr/include/opencv4 even when OpenCV is
# not installed; drop include folders that do not exist rather than pull in OpenCV.
get_target_property(_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
set(_oiio_existing "")
foreach(dir ${_oiio_includes})
  if(EXISTS "${dir}")
    list(APPEND _oiio_existing "${dir}")
  endif()
endforeach()
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_existing}")
# The module resolves the pipeline's symbols (GaitTimeline, AtomicFile, ...)
# from the executable that loads it (ENABLE_EXPORTS below), so it holds only
# its own code and one copy of every global (the interrupt flag) exists.
add_library(dogwalk_oiio MODULE ${DOGWALK_OIIO_SOURCES}
            ${PROJECT_SOURCE_DIR}/src/dogwalk/output/oiio_module.cpp)
set_target_properties(dogwalk_oiio PROPERTIES PREFIX "" OUTPUT_NAME dogwalk-oiio)
target_include_directories(dogwalk_oiio PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(dogwalk_oiio PRIVATE OpenImageIO::OpenImageIO fmt::fmt)
set(DOGWALK_INSTALL_MODULEDIR "${CMAKE_INSTALL_LIBDIR}/dogwalk"
    CACHE STRING "Where 'cmake --install' puts dogwalk-oiio.so, under the prefix")

# The data folder (scenes/*.txt and scenes/dogs/, laid out as in the source
# tree) is found at run time relative to the executable (src/dogwalk/app/data_dir.h):
# the source tree only when the executable runs from this build's folder,
# otherwise <bin>/${DOGWALK_INSTALL_DATA_FROM_BIN}. So a copied or installed binary
# never depends on the build tree, and an installed prefix can be moved whole.
set(DOGWALK_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/dogwalk"
    CACHE STRING "Where 'cmake --install' puts the data folder (scenes and dogs), under the prefix")
if(IS_ABSOLUTE "${DOGWALK_INSTALL_DATADIR}")
  set(_data_full "${DOGWALK_INSTALL_DATADIR}")
else()
  set(_data_full "${CMAKE_INSTALL_PREFIX}/${DOGWALK_INSTALL_DATADIR}")
endif()
file(RELATIVE_PATH DOGWALK_INSTALL_DATA_FROM_BIN "${CMAKE_INSTALL_FULL_BINDIR}" "${_data_full}")
if(IS_ABSOLUTE "${DOGWALK_INSTALL_MODULEDIR}")
  set(_module_full "${DOGWALK_INSTALL_MODULEDIR}")
else()
  set(_module_full "${CMAKE_INSTALL_PREFIX}/${DOGWALK_INSTALL_MODULEDIR}")
endif()
file(RELATIVE_PATH DOGWALK_INSTALL_MODULE_FROM_BIN "${CMAKE_INSTALL_FULL_BINDIR}" "${_module_full}")
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/dogwalk/output/image_module.cpp PROPERTIES
  COMPILE_DEFINITIONS "DOGWALK_INSTALLED_MODULE_FROM_BIN=\"${DOGWALK_INSTALL_MODULE_FROM_BIN}\"")
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/dogwalk/app/data_dir.cpp PROPERTIES
  COMPILE_DEFINITIONS "DOGWALK_BUILD_BIN_DIR=\"$<TARGET_FILE_DIR:dogwalk>\";DOGWALK_INSTALLED_DATA_FROM_BIN=\"${DOGWALK_INSTALL_DATA_FROM_BIN}\"")

file(GLOB DOGWALK_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(dogwalk ${DOGWALK_CLI_SOURCES})
# The OpenImageIO module takes the pipeline's symbols from the executable.
set_target_properties(dogwalk PROPERTIES ENABLE_EXPORTS ON)
add_dependencies(dogwalk dogwalk_oiio)
target_link_libraries(dogwalk PRIVATE dogwalk_core CLI11::CLI11)

# cmake --install build --prefix DIR: the binary, the data folder, the docs.
install(TARGETS dogwalk RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS dogwalk_oiio LIBRARY DESTINATION ${DOGWALK_INSTALL_MODULEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes DESTINATION ${DOGWALK_INSTALL_DATADIR}
        FILES_MATCHING PATTERN "*.txt" PATTERN "*.dog")
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs DESTINATION ${CMAKE_INSTALL_DOCDIR})

# cpack -G DEB (in the build folder): dogwalk_<version>_<arch>.deb installing
# under /usr; dpkg-shlibdeps (dpkg-dev) derives Depends from the binary's libraries.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME dogwalk)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "renders a speed-over-time script as a walking dog")
string(CONCAT CPACK_PACKAGE_DESCRIPTION
    "dogwalk turns a speed-over-time script into PNG or EXR frames of a wireframe dog that "
    "walks, trots and gallops (Mizuno, Tabuchi and Muraoka's procedural dog locomotion), and "
    "writes gait traces, footfall diagrams and BVH motion.")
set(CPACK_PACKAGE_CONTACT "dogwalk maintainers <maintainers@users.noreply.dogwalk.example>"
    CACHE STRING "Maintainer of the .deb package")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
include(CPack)

if(DOGWALK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB_RECURSE DOGWALK_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/*_test.cpp)
  # Two test programs. Tests that read images back with OpenImageIO (as an
  # independent decoder), compare goldens or draw diagrams in-process go to
  # dogwalk_image_tests; every other test to dogwalk_tests, which links only
  # the core. CTest starts one process per test, and Debian's OpenImageIO
  # loads about 260 shared libraries at each start (0.3-0.5 s, more under
  # ASan), which was most of the suite's time. A file is an image test when
  # it includes an OpenImageIO header, the golden helpers or the diagram.
  set(DOGWALK_IMAGE_TEST_SOURCES "")
  foreach(src ${DOGWALK_TEST_SOURCES})
    file(STRINGS ${src} _image_includes
         REGEX "#include [<\"](OpenImageIO/|golden/golden\\.h|dogwalk/output/footfall_diagram\\.h)")
    if(_image_includes)
      list(APPEND DOGWALK_IMAGE_TEST_SOURCES ${src})
    endif()
  endforeach()
  list(REMOVE_ITEM DOGWALK_TEST_SOURCES ${DOGWALK_IMAGE_TEST_SOURCES})
  add_executable(dogwalk_tests ${DOGWALK_TEST_SOURCES})
  target_link_libraries(dogwalk_tests PRIVATE dogwalk_core GTest::gtest_main OpenEXR::OpenEXR
                                              nlohmann_json::nlohmann_json)
  add_executable(dogwalk_image_tests ${DOGWALK_IMAGE_TEST_SOURCES} ${DOGWALK_OIIO_SOURCES})
  target_link_libraries(dogwalk_image_tests PRIVATE dogwalk_core GTest::gtest_main
                                                    OpenImageIO::OpenImageIO OpenEXR::OpenEXR)
  foreach(t dogwalk_tests dogwalk_image_tests)
    target_include_directories(${t} SYSTEM PRIVATE ${TINYGLTF_INCLUDE_DIR})
    target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
    target_compile_definitions(${t} PRIVATE
      DOGWALK_BINARY="$<TARGET_FILE:dogwalk>"
      DOGWALK_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests")
    add_dependencies(${t} dogwalk dogwalk_oiio)
    gtest_discover_tests(${t} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
  endforeach()
  # No stage includes a header of a later one (README.md, "Layout").
  add_test(NAME layering
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P
                   ${PROJECT_SOURCE_DIR}/tests/layering_test.cmake)
  # The installed binary, relocated, with the source and build trees hidden
  # (tests/install/). Exit 77: the .deb tools are missing.
  add_test(NAME install.prefix
           COMMAND ${PROJECT_SOURCE_DIR}/tests/install/install_test.sh
                   ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} $<TARGET_FILE:dogwalk> ${PROJECT_SOURCE_DIR}
                   ${PROJECT_VERSION})
  add_test(NAME install.deb
           COMMAND ${PROJECT_SOURCE_DIR}/tests/install/deb_test.sh
                   ${CMAKE_CPACK_COMMAND} ${PROJECT_BINARY_DIR} $<TARGET_FILE:dogwalk> ${PROJECT_SOURCE_DIR}
                   ${PROJECT_VERSION})
  set_tests_properties(install.deb PROPERTIES SKIP_RETURN_CODE 77)
  # Both install from the build tree, which writes its install_manifest.txt.
  set_tests_properties(install.prefix install.deb PROPERTIES RESOURCE_LOCK dogwalk_install)
  # The core starts without OpenImageIO; diagram loads it through the module.
  add_test(NAME lean_core
           COMMAND ${PROJECT_SOURCE_DIR}/tests/lean_core_test.sh $<TARGET_FILE:dogwalk> ${PROJECT_SOURCE_DIR})
  # Measured figures stand only in docs/figures.md (scripts/figures.sh writes it);
  # other docs link to its rows. Reads Markdown only, runs no benchmark.
  add_test(NAME docs.figures_have_one_source
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-figures.sh ${PROJECT_SOURCE_DIR})
  # scripts/make-video.sh and the README's ffmpeg line: pixel format, fps, frame count, colour tags.
  add_test(NAME video.make_video
           COMMAND ${PROJECT_SOURCE_DIR}/tests/video/make_video_test.sh $<TARGET_FILE:dogwalk>
                   ${PROJECT_SOURCE_DIR})
  # Exported glTF passes the Khronos glTF Validator (installed by scripts/setup.sh).
  add_test(NAME gltf.validator
           COMMAND ${PROJECT_SOURCE_DIR}/tests/gltf-validator/validate_test.sh $<TARGET_FILE:dogwalk>
                   ${PROJECT_SOURCE_DIR})
  add_test(NAME docs.check_figures_self_test
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-figures.sh --self-test)
  # The render-farm paths of docs/scale-out.md, run for real: Slurm on a
  # private one-node cluster the test starts and stops, GNU parallel, and the
  # OpenJD template's commands. Label `farm`: scripts/sanitize.sh leaves them
  # out (they test the scripts; the sanitized binary adds only minutes).
  add_test(NAME farm.slurm
           COMMAND ${PROJECT_SOURCE_DIR}/tests/farm/slurm_test.sh $<TARGET_FILE:dogwalk>
                   ${PROJECT_SOURCE_DIR})
  add_test(NAME farm.parallel
           COMMAND ${PROJECT_SOURCE_DIR}/tests/farm/parallel_test.sh $<TARGET_FILE:dogwalk>
                   ${PROJECT_SOURCE_DIR})
  # Debian's python3 by its path: python3-yaml is installed for it, not for a
  # pyenv or venv python3 that may come first on PATH.
  add_test(NAME farm.openjd
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/farm/openjd_test.py
                   $<TARGET_FILE:dogwalk> ${PROJECT_SOURCE_DIR})
  set_tests_properties(farm.slurm farm.parallel farm.openjd PROPERTIES LABELS farm TIMEOUT 300)
endif()

if(DOGWALK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB DOGWALK_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*_bench.cpp)
  foreach(src ${DOGWALK_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE dogwalk_core benchmark::benchmark)
  endforeach()
  add_subdirectory(bench/tools)  # whole-process baselines (libpng, Cairo, OIIO)
endif()
