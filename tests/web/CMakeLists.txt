# The runtime in the browser: the WebAssembly build against jcf-render, pixel by pixel, and the
# live preview of `jcfc serve` (release builds only: the sanitized binaries would only make them
# slower, the module is the same). Both build the page: one at a time.
if(NOT JCF_SANITIZE)
  add_test(NAME web_pixel_agreement
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/web_test.sh $<TARGET_FILE:jcf-render> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(web_pixel_agreement PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900
                                                      RESOURCE_LOCK web_build)
  add_test(NAME jcfc_serve_browser
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/serve_test.sh $<TARGET_FILE:jcfc> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(jcfc_serve_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900
                                                     RESOURCE_LOCK web_build)
  # --lan in a network namespace of its own (root: unshare --net; skipped without).
  add_test(NAME jcfc_serve_lan
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lan_test.sh $<TARGET_FILE:jcfc> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(jcfc_serve_lan PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900
                                                 RESOURCE_LOCK web_build)
endif()
