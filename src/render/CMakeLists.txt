if(KECRA_GL_BACKEND STREQUAL "osmesa")
  set(_gl_source gl_context_osmesa.cpp)
  set(_gl_libs PkgConfig::OSMESA)  # no libOpenGL/libEGL: MuJoCo's loader must find OSMesa
else()
  set(_gl_source gl_context_egl.cpp)
  set(_gl_libs OpenGL::EGL)
endif()
add_library(kecra_render STATIC camera.cpp image_io.cpp renderer.cpp video.cpp ${_gl_source})
target_link_libraries(kecra_render
  PUBLIC kecra_sim opencv_core opencv_videoio
  PRIVATE opencv_imgproc opencv_imgcodecs ${_gl_libs})
