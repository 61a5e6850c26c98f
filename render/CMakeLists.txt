# The renderer: OSMesa (headless OpenGL on llvmpipe) for the 3-D views, OpenCV (core and
# imgproc) for images and their text, libpng for PNG files, gnuplot (a separate program, run
# with a generated script) for the plots. OpenCV's videoio, which pulls in FFmpeg and GStreamer,
# lives in the module libblunt_video.so, loaded only when a video is made (render/video.hpp).
find_package(OpenCV REQUIRED COMPONENTS core imgproc videoio)
find_package(PNG REQUIRED)
file(GLOB_RECURSE render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER render_sources EXCLUDE REGEX ".*/video_module/.*")
add_library(blunt_render STATIC ${render_sources})
target_link_libraries(blunt_render PUBLIC blunt_injury opencv_core opencv_imgproc
  PRIVATE PkgConfig::OSMESA PNG::PNG ${CMAKE_DL_LIBS})
target_include_directories(blunt_render SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})

add_library(blunt_video MODULE ${CMAKE_CURRENT_SOURCE_DIR}/video_module/blunt_video.cpp)
target_link_libraries(blunt_video PRIVATE opencv_core opencv_videoio)
target_include_directories(blunt_video SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
set_target_properties(blunt_video PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
add_dependencies(blunt_render blunt_video)
target_compile_definitions(blunt_render PRIVATE
  BLUNT_VIDEO_MODULE="$<TARGET_FILE:blunt_video>")
