# diffloc::render — offscreen figures: OSMesa (OpenGL without a display), libpng, FreeType.
# Only the command line's `render` command uses it; the localizer and simulator do not.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
add_library(diffloc_render STATIC
  image.cpp
  text.cpp
  canvas.cpp
  plot.cpp
  scene.cpp
)
add_library(diffloc::render ALIAS diffloc_render)
target_include_directories(diffloc_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(diffloc_render PUBLIC diffloc::core PRIVATE PkgConfig::OSMESA PNG::PNG
                      Freetype::Freetype diffloc::warnings)
