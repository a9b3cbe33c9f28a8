// scribble studio: a local web app inside the binary (docs/studio.md). An HTTP server on one
// address serves the embedded page and the job API; jobs render photos with the CLI's option
// names and code (request.hpp) on a bounded queue (jobs.hpp).
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "cli.hpp"
#include "jobs.hpp"

namespace scribble::studio {

struct StudioOptions {
  std::string host = "127.0.0.1";  // the address to listen on (loopback unless told)
  int port = 8080;                 // 0: any free port (bind() returns it)
  std::size_t max_upload = std::size_t{64} << 20;  // bytes of one request body, else 413
  QueueLimits queue;                               // workers: one per core by default
  cli::GlobalOptions global;                       // pixel limit and memory budget of a job
};

class Studio {
 public:
  // Creates the studio's temporary folder. Throws Error when it cannot.
  explicit Studio(StudioOptions options);
  ~Studio();  // stops, cancels the jobs and removes the temporary folder
  Studio(const Studio&) = delete;
  Studio& operator=(const Studio&) = delete;

  // Binds the address; returns the port. Throws Error("studio", ...) when it cannot.
  int bind();
  // Serves until stop(). REQUIRES: bind() succeeded.
  void run();
  // Stops run() (from another thread; once run() has started, see running()).
  void stop();
  bool running() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace scribble::studio
