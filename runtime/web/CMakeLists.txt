# jcf_web: the runtime as a WebAssembly module (jcf_web.js + jcf_web.wasm) and the page that
# drives it (index.html, app.js), all in ${CMAKE_BINARY_DIR}/web. Platform code only: the WebGL 2
# context, the pointer events and the entry points; everything drawn goes through jcf_render.
add_executable(jcf_web exports.cpp web_app.cpp webgl_context.cpp)
target_link_libraries(jcf_web PRIVATE jcf_scene jcf_render jcf_molecule jcf_bundle)
jcf_project_warnings(jcf_web)
set_target_properties(jcf_web PROPERTIES SUFFIX ".js" RUNTIME_OUTPUT_DIRECTORY
                                                      ${CMAKE_BINARY_DIR}/web)
target_link_options(jcf_web PRIVATE
  -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sALLOW_MEMORY_GROWTH=1
  -sMODULARIZE=1 -sEXPORT_NAME=createJcfModule -sENVIRONMENT=web
  -sEXPORTED_FUNCTIONS=_malloc,_free
  -sEXPORTED_RUNTIME_METHODS=ccall,cwrap,UTF8ToString,HEAPU8)
foreach(page index.html app.js serve.html serve.js)
  configure_file(${page} ${CMAKE_BINARY_DIR}/web/${page} COPYONLY)
endforeach()
