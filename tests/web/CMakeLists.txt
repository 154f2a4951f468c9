# The runtime in the browser: the WebAssembly build against molrender, pixel by pixel (release
# builds only: the sanitized molrender would only make it slower, the module is the same).
if(NOT JCF_SANITIZE)
  add_test(NAME web_pixel_agreement
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/web_test.sh $<TARGET_FILE:molrender> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(web_pixel_agreement PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()
