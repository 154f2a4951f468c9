# jcf_serve: `jcfc serve`, the live preview (docs/compiler.md "Live preview: jcfc serve"): the
# HTTP side on cpp-httplib with its own request-head guard, the served files, the event stream,
# the --lan token and QR code, the device frame time; the only library that links an HTTP server.
add_library(jcf_serve STATIC serve_command.cpp preview_http.cpp guarded_http_server.cpp
                             request_head.cpp preview_state.cpp served_files.cpp file_watcher.cpp
                             access_token.cpp lan_address.cpp terminal_qr.cpp
                             device_frame_time.cpp)
target_include_directories(jcf_serve PUBLIC ${PROJECT_SOURCE_DIR}/compiler)
# Debian's cpp-httplib 0.11 is a shared library (its pkg-config file carries its defines);
# libqrencode draws the --lan URL's QR code.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
pkg_check_modules(QRENCODE REQUIRED IMPORTED_TARGET libqrencode)
target_link_libraries(jcf_serve PUBLIC jcf_session
                                PRIVATE PkgConfig::CPP_HTTPLIB PkgConfig::QRENCODE jcf_molecule)
target_compile_definitions(jcf_serve PRIVATE JCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
jcf_project_warnings(jcf_serve)
