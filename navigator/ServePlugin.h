#pragma once
// libvolt_serve.so: `volt serve` behind a C interface, so that only that command loads the HTTP
// server and what Debian's cpp-httplib links (OpenSSL, brotli: 25,000 relocations that every
// other command would process at start-up). tools/commands/Serve.cpp loads it (util/Plugin.h).
//
//   volt_serve_plugin(scene, host, port, error, sizeof error)  // until SIGINT or SIGTERM

#include <cstddef>

extern "C" {
/// Opens the scene, binds, prints the page's address and serves until interrupted; 0, or 1 with
/// the one-line reason in `error`.
int volt_serve_plugin(const char* scene, const char* host, int port, char* error, std::size_t errorSize);
}
