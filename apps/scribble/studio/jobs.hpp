// The studio's jobs: a bounded queue run by a fixed number of workers (one per core), each job
// cancellable (its progress callback then returns false and the stage throws Cancelled), and
// finished jobs kept for a while, then dropped, so memory and disk stay bounded.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "scribble/progress.hpp"

namespace scribble::studio {

enum class JobState { kQueued, kRunning, kDone, kFailed, kCancelled };
const char* state_name(JobState state);  // "queued", "running", ...

// What a finished job leaves: defined by whoever submits the work (render_job.hpp).
struct Outcome;

// The work of a job: runs in a worker, reports through `progress` (which returns false once
// the job is cancelled), throws scribble::Error on failure and Cancelled when stopped.
using Work = std::function<std::shared_ptr<const Outcome>(const ProgressCallback& progress)>;

struct QueueLimits {
  int workers = 1;                // jobs running at once, >= 1
  std::size_t max_queued = 16;    // jobs waiting; submit() refuses more
  double keep_seconds = 600.0;    // a finished job is dropped this long after it ends
  std::size_t max_kept = 32;      // ... or when more jobs than this have finished (oldest first)
  double abandon_seconds = 60.0;  // an unfinished job nobody asked about for this long is cancelled
};

struct JobStatus {
  JobState state = JobState::kQueued;
  std::string stage;      // the stage under way (render()'s names, "evaluate", "write")
  double progress = 0.0;  // 0..1, the whole job
  std::string error;      // failed: scribble's one-line message
  std::size_t ahead = 0;  // queued: jobs before this one
  std::string command;    // as submitted: the equivalent command line
  std::shared_ptr<const Outcome> outcome;  // done
};

class JobQueue {
 public:
  explicit JobQueue(const QueueLimits& limits);
  ~JobQueue();  // cancels every job and joins the workers
  JobQueue(const JobQueue&) = delete;
  JobQueue& operator=(const JobQueue&) = delete;

  // The new job's id (unguessable hex), or nullopt when max_queued jobs are already waiting.
  std::optional<std::string> submit(Work work, std::string command = {});
  // The job's status, and a sign of life that keeps it from being abandoned; nullopt when no
  // such job (never was, or dropped).
  std::optional<JobStatus> status(const std::string& id);
  // Cancels a queued or running job (a running one stops at its next progress report); drops
  // a finished one. False when no such job.
  bool cancel(const std::string& id);
  // Jobs running and waiting.
  std::size_t running() const;
  std::size_t queued() const;

 private:
  using Clock = std::chrono::steady_clock;
  struct Job {
    Work work;
    JobStatus status;
    bool cancel = false;
    Clock::time_point seen = Clock::now(), finished{};
  };
  void worker();
  void reap(Clock::time_point now);  // REQUIRES: mutex_ held
  void finish(const std::string& id, Job& job, JobState state);

  QueueLimits limits_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::map<std::string, std::shared_ptr<Job>> jobs_;
  std::vector<std::string> waiting_;   // queued ids, oldest first
  std::vector<std::string> finished_;  // finished ids, oldest first
  std::size_t running_ = 0;
  std::vector<std::thread> workers_;
  std::thread reaper_;
};

}  // namespace scribble::studio
