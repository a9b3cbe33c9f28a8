// scribble studio: serves the studio (studio.hpp) until SIGINT/SIGTERM.
#include <spawn.h>
#include <sys/wait.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>

#include "cli.hpp"
#include "scribble/error.hpp"
#include "signals.hpp"
#include "studio.hpp"

extern char** environ;

namespace scribble::cli {
namespace {

// Opens `url` in the desktop's browser (xdg-open); says so when there is none.
void open_browser(const GlobalOptions& global, const std::string& url) {
  pid_t pid = 0;
  std::string program = "xdg-open";
  char* argv[] = {program.data(), const_cast<char*>(url.c_str()), nullptr};
  if (::posix_spawnp(&pid, "xdg-open", nullptr, nullptr, argv, environ) != 0) {
    summary(global, "warning: --open: cannot run xdg-open; open " + url + " yourself");
    return;
  }
  std::thread([pid] { ::waitpid(pid, nullptr, 0); }).detach();
}

}  // namespace

Runner add_studio_command(CLI::App& app, const GlobalOptions& global) {
  auto* cmd = app.add_subcommand(
      "studio", "A local web app: try styles on a photo, compare them, download the plot");
  cmd->footer(
      "Serves the studio's page and its HTTP API (docs/studio.md) on one address, by default\n"
      "127.0.0.1 (this machine only). Requests naming another host are refused.\n\n"
      "Examples:\n"
      "  scribble studio --open          # http://127.0.0.1:8080/ in the browser\n"
      "  scribble studio --port 0        # any free port (printed)");
  struct Args {
    studio::StudioOptions options;
    bool open = false;
    std::string max_upload;  // empty: StudioOptions' default
    int workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--port", args->options.port, "TCP port (default 8080; 0: any free port)")
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--host", args->options.host,
                  "Address to listen on (default 127.0.0.1; 0.0.0.0 for every interface: anyone "
                  "on the network can then use it)");
  cmd->add_flag("--open", args->open, "Open the page in the desktop's browser");
  cmd->add_option("--max-upload", args->max_upload,
                  "Refuse uploads larger than this (default " +
                      std::to_string(studio::StudioOptions{}.max_upload >> 20) +
                      "M; K, M, G suffixes)");
  cmd->add_option("--workers", args->workers,
                  "Jobs rendering at once (default one per core; more wait in a queue)")
      ->check(CLI::Range(1, 256));
  return [cmd, args, &global] {
    if (!cmd->parsed()) return;
    studio::StudioOptions o = args->options;
    if (!args->max_upload.empty()) {
      o.max_upload = static_cast<std::size_t>(parse_bytes(args->max_upload, "--max-upload"));
    }
    o.queue.workers = args->workers;
    o.global = global;
    studio::Studio server(o);
    const int port = server.bind();
    const std::string host = o.host.find(':') != std::string::npos ? "[" + o.host + "]" : o.host;
    const std::string url = "http://" + (o.host == "0.0.0.0" ? std::string("127.0.0.1") : host) +
                            ":" + std::to_string(port) + "/";
    // On stdout, flushed, for whoever started it (a script, a test) to read the port.
    std::cout << "scribble studio: " << url << std::endl;
    summary(global, "studio at " + url + " (Ctrl-C stops it)");
    if (args->open) open_browser(global, url);
    std::atomic<bool> done{false};
    std::thread watcher([&] {
      while (!done) {
        if (interrupted()) {
          stop_watchdog();  // a clean stop follows: the jobs are cancelled, the files removed
          while (!done && !server.running())
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
          server.stop();
          return;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    });
    server.run();
    done = true;
    watcher.join();
    if (interrupted()) summary(global, "studio stopped");
  };
}

}  // namespace scribble::cli
