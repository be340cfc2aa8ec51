# Whole-process baselines for scripts/bench-render.sh (docs/performance.md):
# the PNG encode floor (libpng), the Cairo baseline and the EXR floor (OIIO).
# Bench-only dependencies: the product writes PNG on libdeflate, EXR on OpenEXR.
# Next to dogwalk and the other benchmarks: build/png_floor etc.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(DOGWALK_LIBPNG IMPORTED_TARGET libpng)
  pkg_check_modules(DOGWALK_CAIRO IMPORTED_TARGET cairo)
endif()
if(DOGWALK_LIBPNG_FOUND)
  add_executable(png_floor png_floor.cpp)
  target_link_libraries(png_floor PRIVATE PkgConfig::DOGWALK_LIBPNG Threads::Threads)
else()
  message(STATUS "libpng not found (pkg-config libpng): png_floor not built")
endif()
if(DOGWALK_CAIRO_FOUND AND DOGWALK_LIBPNG_FOUND)
  add_executable(cairo_baseline cairo_baseline.cpp)
  target_link_libraries(cairo_baseline PRIVATE dogwalk_core PkgConfig::DOGWALK_CAIRO
                                               PkgConfig::DOGWALK_LIBPNG)
else()
  message(STATUS "cairo or libpng not found (pkg-config cairo libpng): cairo_baseline not built")
endif()
add_executable(exr_floor exr_floor.cpp)
target_link_libraries(exr_floor PRIVATE OpenImageIO::OpenImageIO Threads::Threads)
# OpenEXR alone, what dogwalk's EXR frames are measured against (issue 18).
add_executable(openexr_floor openexr_floor.cpp)
target_link_libraries(openexr_floor PRIVATE OpenEXR::OpenEXR Threads::Threads)
