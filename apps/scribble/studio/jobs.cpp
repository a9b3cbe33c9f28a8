// The studio's job queue: workers take the oldest waiting job; the progress callback a job's
// work gets records its stage and fraction and answers false once the job is cancelled (by a
// DELETE, by being abandoned, or by the queue stopping). A reaper thread drops finished jobs
// past their keeping time and cancels the abandoned.
#include "jobs.hpp"

#include <algorithm>
#include <random>

#include "scribble/error.hpp"

namespace scribble::studio {

const char* state_name(JobState state) {
  switch (state) {
    case JobState::kQueued:
      return "queued";
    case JobState::kRunning:
      return "running";
    case JobState::kDone:
      return "done";
    case JobState::kFailed:
      return "failed";
    case JobState::kCancelled:
      return "cancelled";
  }
  return "failed";
}

namespace {

std::string new_id() {
  static std::mutex m;
  static std::mt19937_64 rng{[] {
    std::random_device rd;
    return (std::uint64_t{rd()} << 32) ^ rd();
  }()};
  std::lock_guard lock(m);
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(rng()));
  return text;
}

void erase_id(std::vector<std::string>& ids, const std::string& id) {
  ids.erase(std::remove(ids.begin(), ids.end(), id), ids.end());
}

}  // namespace

JobQueue::JobQueue(const QueueLimits& limits) : limits_(limits) {
  limits_.workers = std::max(1, limits_.workers);
  for (int i = 0; i < limits_.workers; ++i) workers_.emplace_back([this] { worker(); });
  reaper_ = std::thread([this] {
    std::unique_lock lock(mutex_);
    while (!stopping_) {
      reap(Clock::now());
      wake_.wait_for(lock, std::chrono::milliseconds(250));
    }
  });
}

JobQueue::~JobQueue() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    for (auto& [id, job] : jobs_) job->cancel = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
  reaper_.join();
}

std::optional<std::string> JobQueue::submit(Work work, std::string command) {
  std::lock_guard lock(mutex_);
  if (waiting_.size() >= limits_.max_queued || stopping_) return std::nullopt;
  const std::string id = new_id();
  auto job = std::make_shared<Job>();
  job->work = std::move(work);
  job->status.command = std::move(command);
  jobs_[id] = job;
  waiting_.push_back(id);
  wake_.notify_all();
  return id;
}

std::optional<JobStatus> JobQueue::status(const std::string& id) {
  std::lock_guard lock(mutex_);
  const auto it = jobs_.find(id);
  if (it == jobs_.end()) return std::nullopt;
  Job& job = *it->second;
  job.seen = Clock::now();
  JobStatus s = job.status;
  if (s.state == JobState::kQueued) {
    s.ahead = static_cast<std::size_t>(std::find(waiting_.begin(), waiting_.end(), id) -
                                       waiting_.begin());
  }
  return s;
}

bool JobQueue::cancel(const std::string& id) {
  std::lock_guard lock(mutex_);
  const auto it = jobs_.find(id);
  if (it == jobs_.end()) return false;
  Job& job = *it->second;
  switch (job.status.state) {
    case JobState::kQueued:
      erase_id(waiting_, id);
      finish(id, job, JobState::kCancelled);
      break;
    case JobState::kRunning:
      job.cancel = true;  // the worker sees it at the next progress report
      break;
    default:  // finished: its results are not wanted any more
      erase_id(finished_, id);
      jobs_.erase(it);
  }
  return true;
}

std::size_t JobQueue::running() const {
  std::lock_guard lock(mutex_);
  return running_;
}

std::size_t JobQueue::queued() const {
  std::lock_guard lock(mutex_);
  return waiting_.size();
}

void JobQueue::finish(const std::string& id, Job& job, JobState state) {
  job.status.state = state;
  job.finished = Clock::now();
  job.work = nullptr;  // what it captured (the image) is not needed any more
  finished_.push_back(id);
}

void JobQueue::worker() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stopping_ || !waiting_.empty(); });
    if (stopping_) return;
    const std::string id = waiting_.front();
    waiting_.erase(waiting_.begin());
    const std::shared_ptr<Job> job = jobs_.at(id);
    job->status.state = JobState::kRunning;
    ++running_;
    const ProgressCallback progress = [this, job](const Progress& p) {
      std::lock_guard inner(mutex_);
      job->status.stage = std::string(p.stage);
      job->status.progress = std::clamp(p.job >= 0.0 ? p.job : p.fraction, 0.0, 1.0);
      return !job->cancel;
    };
    Work work = job->work;
    lock.unlock();
    JobState end = JobState::kDone;
    std::string error;
    std::shared_ptr<const Outcome> outcome;
    try {
      outcome = work(progress);
    } catch (const Cancelled&) {
      end = JobState::kCancelled;
    } catch (const std::bad_alloc&) {
      end = JobState::kFailed;
      error = "memory: out of memory (try a smaller image or fewer points)";
    } catch (const std::exception& e) {
      end = JobState::kFailed;
      error = e.what();
    }
    work = nullptr;
    lock.lock();
    --running_;
    if (job->cancel && end == JobState::kDone) end = JobState::kCancelled;
    job->status.error = error;
    job->status.outcome = end == JobState::kDone ? std::move(outcome) : nullptr;
    if (end == JobState::kDone) job->status.progress = 1.0;
    finish(id, *job, end);
    wake_.notify_all();
  }
}

void JobQueue::reap(Clock::time_point now) {
  const auto age = [now](Clock::time_point t) {
    return std::chrono::duration<double>(now - t).count();
  };
  for (auto& [id, job] : jobs_) {
    const JobState s = job->status.state;
    if ((s == JobState::kQueued || s == JobState::kRunning) &&
        age(job->seen) > limits_.abandon_seconds) {
      if (s == JobState::kQueued) {
        erase_id(waiting_, id);
        finish(id, *job, JobState::kCancelled);
      } else {
        job->cancel = true;
      }
    }
  }
  while (!finished_.empty() &&
         (finished_.size() > limits_.max_kept ||
          age(jobs_.at(finished_.front())->finished) > limits_.keep_seconds)) {
    jobs_.erase(finished_.front());
    finished_.erase(finished_.begin());
  }
}

}  // namespace scribble::studio
