// The studio's HTTP API against a running server (in this process, on a free port), through
// cpp-httplib's client: the guards (foreign Host/Origin, a 300 MB upload, malformed options),
// a whole job and its files, and the queue (two jobs at once, a third waits, a cancel frees
// its slot within a second). docs/studio.md is the contract.
#include "studio.hpp"

#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "scribble/error.hpp"

namespace scribble::studio {
namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class StudioTest : public ::testing::Test {
 protected:
  void SetUp() override {
    StudioOptions o;
    o.port = 0;
    o.max_upload = std::size_t{8} << 20;
    o.queue.workers = 2;
    o.queue.max_queued = 4;
    studio_ = std::make_unique<Studio>(o);
    port_ = studio_->bind();
    thread_ = std::thread([this] { studio_->run(); });
    while (!studio_->running()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    client_ = std::make_unique<httplib::Client>("127.0.0.1", port_);
    client_->set_read_timeout(60, 0);
  }
  void TearDown() override {
    studio_->stop();
    thread_.join();
    studio_.reset();
  }

  // POST /api/jobs with `options` (JSON text) and the built-in sample, or `image` bytes.
  httplib::Result submit(const std::string& options, const std::string* image = nullptr) {
    httplib::MultipartFormDataItems items{{"options", options, "", "application/json"}};
    if (image) items.push_back({"image", *image, "photo.png", "image/png"});
    return client_->Post("/api/jobs", items);
  }
  std::string submit_ok(const std::string& options) {
    const auto r = submit(options);
    EXPECT_TRUE(r);
    if (!r) return "";
    EXPECT_EQ(r->status, 202) << r->body;
    return json::parse(r->body).at("id").get<std::string>();
  }
  json status(const std::string& id) {
    const auto r = client_->Get("/api/jobs/" + id);
    EXPECT_TRUE(r && r->status == 200);
    return r ? json::parse(r->body) : json{};
  }
  // Polls until the job's state is `state` (or `timeout` passes); returns the last status.
  json wait_for(const std::string& id, const std::string& state, double timeout = 300.0) {
    const auto start = Clock::now();
    json s;
    while (std::chrono::duration<double>(Clock::now() - start).count() < timeout) {
      s = status(id);
      if (s.value("state", "") == state) return s;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return s;
  }
  std::string error_of(const httplib::Result& r) { return json::parse(r->body).at("error"); }

  std::unique_ptr<Studio> studio_;
  int port_ = 0;
  std::thread thread_;
  std::unique_ptr<httplib::Client> client_;
};

// A job long enough to be cancelled while it runs.
constexpr char kLongJob[] = R"({"style": "tsp", "points": 200000, "iterations": 500})";

TEST_F(StudioTest, ServesThePageAndItsFacts) {
  const auto page = client_->Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->get_header_value("Content-Type").find("text/html"), std::string::npos);
  EXPECT_NE(page->body.find("scribble studio"), std::string::npos);
  EXPECT_FALSE(page->get_header_value("Content-Security-Policy").empty());
  const auto info = client_->Get("/api/info");
  ASSERT_TRUE(info);
  const json j = json::parse(info->body);
  EXPECT_EQ(j.at("workers"), 2);
  EXPECT_EQ(j.at("styles").at(1).at("name"), "tsp");
  EXPECT_EQ(j.at("downloads").size(), 5u);
  const auto sample = client_->Get("/api/sample.png");
  ASSERT_TRUE(sample);
  EXPECT_EQ(sample->body.substr(1, 3), "PNG");
  const auto missing = client_->Get("/nothing");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
}

TEST_F(StudioTest, RefusesAForeignHostOrOrigin) {
  const std::string port = std::to_string(port_);
  const auto foreign = client_->Get("/api/info", {{"Host", "attacker.example:" + port}});
  ASSERT_TRUE(foreign);
  EXPECT_EQ(foreign->status, 403);
  EXPECT_NE(error_of(foreign).find("attacker.example"), std::string::npos);
  const auto wrong_port = client_->Get("/", {{"Host", "127.0.0.1:1"}});
  ASSERT_TRUE(wrong_port);
  EXPECT_EQ(wrong_port->status, 403);
  const auto no_port = client_->Get("/", {{"Host", "127.0.0.1"}});  // that is port 80
  ASSERT_TRUE(no_port);
  EXPECT_EQ(no_port->status, 403);
  const auto origin = client_->Get("/api/info", {{"Origin", "http://attacker.example"}});
  ASSERT_TRUE(origin);
  EXPECT_EQ(origin->status, 403);
  const auto post = client_->Post("/api/jobs", {{"Host", "attacker.example"}}, "{}", "text/plain");
  ASSERT_TRUE(post);
  EXPECT_EQ(post->status, 403);
  const auto own = client_->Get(
      "/api/info", {{"Host", "localhost:" + port}, {"Origin", "http://127.0.0.1:" + port}});
  ASSERT_TRUE(own);
  EXPECT_EQ(own->status, 200);
}

TEST_F(StudioTest, RefusesAHugeUploadAndStaysUp) {
  // 300 MB, generated as it is sent: neither side holds it.
  constexpr std::size_t kBytes = std::size_t{300} << 20;
  static const std::string chunk(std::size_t{1} << 16, 'x');
  const auto r = client_->Post(
      "/api/jobs", kBytes,
      [](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
        (void)offset;
        return sink.write(chunk.data(), std::min(length, chunk.size()));
      },
      "multipart/form-data; boundary=scribble");
  ASSERT_TRUE(r) << httplib::to_string(r.error());
  EXPECT_EQ(r->status, 413);
  EXPECT_NE(error_of(r).find("8 MiB"), std::string::npos) << r->body;
  const auto after = client_->Get("/api/info");
  ASSERT_TRUE(after);
  EXPECT_EQ(after->status, 200);
}

TEST_F(StudioTest, MalformedOptionsAre400WithTheReason) {
  const auto expect_400 = [&](const std::string& options, const std::string& reason) {
    const auto r = submit(options);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 400) << options;
    EXPECT_NE(error_of(r).find(reason), std::string::npos) << options << " -> " << r->body;
  };
  expect_400(R"({"poinst": 2000})", "unknown option 'poinst', did you mean 'points'?");
  expect_400(R"({"points": 0})", "points: ");
  expect_400(R"({"points": "many"})", "--points");
  expect_400(R"({"style": "vornoi"})", "did you mean 'voronoi'?");
  expect_400(R"({"pen-width": "0.3", "page": "a9"})", "page: unknown page 'a9'");
  expect_400(R"({"calibrate": 11})", "calibrate: ");
  expect_400(R"({"no-preprocess": "yes"})", "no-preprocess: expected true or false");
  expect_400(R"({"style": ["tsp"]})", "style: expected a number or a string");
  expect_400(R"({"threads": 8})", "threads: is set by the studio");
  expect_400(R"({"output": "/etc/passwd"})", "unknown option 'output'");
  expect_400(R"([1, 2])", "expected a JSON object");
  expect_400(R"({"points": )", "not valid JSON");
  const std::string not_an_image = "GIF89a, or nothing at all";
  const auto r = submit("{}", &not_an_image);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
}

TEST_F(StudioTest, RendersAJobAndServesItsFiles) {
  const std::string photo = read_file(std::string(SCRIBBLE_SOURCE_DIR) + "/data/camera.png");
  const auto posted = submit(R"({"style": "tsp", "points": 400, "calibrate": 0})", &photo);
  ASSERT_TRUE(posted);
  ASSERT_EQ(posted->status, 202) << posted->body;
  const json job = json::parse(posted->body);
  EXPECT_EQ(job.at("command"),
            "scribble render photo.png -o drawing.svg --calibrate 0 --points 400 --style tsp");
  const std::string id = job.at("id");
  const json done = wait_for(id, "done");
  ASSERT_EQ(done.value("state", ""), "done") << done.dump();
  const json& result = done.at("result");
  EXPECT_EQ(result.at("points"), 400);
  EXPECT_EQ(result.at("plot").at("pen_lifts"), 1);  // a tour is one stroke
  EXPECT_GT(result.at("plot").at("minutes").get<double>(), 0.0);
  const json& tone = result.at("tone").at("sigmas").at(0);
  EXPECT_GT(tone.at("gamma").get<double>(), 0.5);
  EXPECT_LT(tone.at("mae").get<double>(), 0.2);
  EXPECT_FALSE(tone.at("curve").empty());
  const std::pair<const char*, std::string> files[] = {
      {"result.svg", "<svg"}, {"result.pdf", "%PDF"}, {"result.png", "PNG"},
      {"result.hpgl", "IN;"}, {"result.gcode", "G"},  {"preview.svg", "<path"},
      {"blur.png", "PNG"}};
  for (const auto& [name, content] : files) {
    const auto f = client_->Get("/api/jobs/" + id + "/" + name);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->status, 200) << name;
    EXPECT_NE(f->body.find(content), std::string::npos) << name;
  }
  const auto attachment = client_->Get("/api/jobs/" + id + "/result.gcode");
  EXPECT_NE(attachment->get_header_value("Content-Disposition").find("attachment"),
            std::string::npos);
  const auto unknown = client_->Get("/api/jobs/" + id + "/secrets.txt");
  EXPECT_EQ(unknown->status, 404);
  const auto dropped = client_->Delete("/api/jobs/" + id);
  EXPECT_EQ(dropped->status, 200);
  EXPECT_EQ(client_->Get("/api/jobs/" + id)->status, 404);
  EXPECT_EQ(client_->Get("/api/jobs/" + id + "/result.svg")->status, 404);
}

TEST_F(StudioTest, TwoJobsRunAThirdQueuesACancelFreesItsSlot) {
  const std::string a = submit_ok(kLongJob), b = submit_ok(kLongJob), c = submit_ok(kLongJob);
  ASSERT_EQ(wait_for(a, "running", 30).value("state", ""), "running");
  ASSERT_EQ(wait_for(b, "running", 30).value("state", ""), "running");
  const json waiting = status(c);
  EXPECT_EQ(waiting.value("state", ""), "queued");
  EXPECT_EQ(waiting.value("ahead", -1), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // well into their work
  EXPECT_EQ(status(c).value("state", ""), "queued");

  const auto start = Clock::now();
  ASSERT_EQ(client_->Delete("/api/jobs/" + a)->status, 200);
  const json cancelled = wait_for(a, "cancelled", 5);
  const json started = wait_for(c, "running", 5);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_EQ(cancelled.value("state", ""), "cancelled");
  EXPECT_EQ(started.value("state", ""), "running");
  EXPECT_LT(seconds, 1.0) << "a cancelled job's slot went to the next after " << seconds << " s";
  std::printf("cancel to the queued job running: %.3f s\n", seconds);

  // A queued job cancels at once; unknown ids are 404.
  const std::string d = submit_ok(kLongJob);
  EXPECT_EQ(client_->Delete("/api/jobs/" + d)->status, 200);
  EXPECT_EQ(status(d).value("state", ""), "cancelled");
  EXPECT_EQ(client_->Delete("/api/jobs/0123456789abcdef")->status, 404);
  for (const std::string& id : {b, c}) {
    client_->Delete("/api/jobs/" + id);
    EXPECT_EQ(wait_for(id, "cancelled", 5).value("state", ""), "cancelled");
  }
}

TEST_F(StudioTest, ABoundedQueueRefusesMore) {
  std::vector<std::string> ids;
  for (int i = 0; i < 2; ++i) ids.push_back(submit_ok(kLongJob));
  for (const std::string& id : ids) wait_for(id, "running", 30);
  for (int i = 0; i < 4; ++i) ids.push_back(submit_ok(kLongJob));  // max_queued
  const auto full = submit(kLongJob);
  ASSERT_TRUE(full);
  EXPECT_EQ(full->status, 503);
  EXPECT_NE(error_of(full).find("queue"), std::string::npos);
  for (const std::string& id : ids) client_->Delete("/api/jobs/" + id);
}

TEST(StudioLimitsTest, APhotoOverThePixelLimitIs400WithTheReason) {
  StudioOptions o;
  o.port = 0;
  o.global.max_pixels = 10000;  // camera.png has 512 x 512
  Studio studio(o);
  const int port = studio.bind();
  std::thread server([&] { studio.run(); });
  while (!studio.running()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  httplib::Client client("127.0.0.1", port);
  const std::string photo = read_file(std::string(SCRIBBLE_SOURCE_DIR) + "/data/camera.png");
  const auto r = client.Post(
      "/api/jobs", httplib::MultipartFormDataItems{{"options", "{}", "", "application/json"},
                                                   {"image", photo, "camera.png", "image/png"}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_NE(json::parse(r->body).at("error").get<std::string>().find("pixels"), std::string::npos)
      << r->body;
  studio.stop();
  server.join();
}

// The queue itself, with work that runs until it is cancelled.
Work endless(std::atomic<int>& started) {
  return [&started](const ProgressCallback& progress) -> std::shared_ptr<const Outcome> {
    ++started;
    for (;;) {
      report_progress(progress, "spin", 0.5);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  };
}

TEST(JobQueueTest, CancelsAbandonedJobsAndDropsFinishedOnes) {
  QueueLimits limits;
  limits.workers = 1;
  limits.abandon_seconds = 0.3;
  limits.keep_seconds = 0.6;
  std::atomic<int> started{0};
  JobQueue queue(limits);
  const std::string a = *queue.submit(endless(started));
  const std::string b = *queue.submit(endless(started));
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));  // nobody asks: both abandoned
  const auto sa = queue.status(a), sb = queue.status(b);
  ASSERT_TRUE(sa && sb);
  EXPECT_EQ(sa->state, JobState::kCancelled);
  EXPECT_EQ(sb->state, JobState::kCancelled);
  EXPECT_EQ(queue.running(), 0u);
  std::this_thread::sleep_for(std::chrono::milliseconds(1200));  // past keep_seconds
  EXPECT_FALSE(queue.status(a));
  EXPECT_FALSE(queue.status(b));
}

TEST(JobQueueTest, AFailureIsReportedWithItsMessage) {
  JobQueue queue(QueueLimits{});
  const std::string id = *queue.submit(
      [](const ProgressCallback&) -> std::shared_ptr<const Outcome> {
        throw Error("points", "too many for this image");
      },
      "scribble render -o x.svg");
  std::optional<JobStatus> s;
  for (int i = 0; i < 500; ++i) {
    s = queue.status(id);
    if (s && s->state == JobState::kFailed) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(s);
  EXPECT_EQ(s->state, JobState::kFailed);
  EXPECT_EQ(s->error, "points: too many for this image");
  EXPECT_EQ(s->command, "scribble render -o x.svg");
}

}  // namespace
}  // namespace scribble::studio
