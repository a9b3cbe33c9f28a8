// The studio's HTTP server (cpp-httplib): the embedded page, the job API of docs/studio.md, and
// the guards in front of them. Requests whose Host (or Origin) is not this server's own are
// refused before anything else runs (a page elsewhere that renamed itself to 127.0.0.1 by DNS
// rebinding cannot reach the API); request bodies are bounded (413); a job's options go through
// the CLI's parser and its image through the library's decoder with the pixel limit.
#include <httplib.h>
#include <stdlib.h>  // mkdtemp

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "render_job.hpp"
#include "request.hpp"
#include "scribble/error.hpp"
#include "scribble/pipeline.hpp"
#include "scribble/style.hpp"
#include "studio.hpp"

namespace scribble::detail {
// Embedded by cmake/EmbedFile.cmake: the page (apps/scribble/studio/page.html) and the
// built-in sample photograph (data/camera.png, also behind sample_image()).
extern const unsigned char kStudioPage[];
extern const std::size_t kStudioPage_size;
extern const unsigned char kSampleCameraPng[];
extern const std::size_t kSampleCameraPng_size;
}  // namespace scribble::detail

namespace scribble::studio {
namespace {

constexpr char kJson[] = "application/json";

void reply(httplib::Response& res, int status, const nlohmann::json& body) {
  res.status = status;
  res.set_content(body.dump(), kJson);
}

void refuse(httplib::Response& res, int status, const std::string& error) {
  reply(res, status, {{"error", error}});
}

std::string mib(std::size_t bytes) {
  std::ostringstream s;
  s << static_cast<double>(bytes) / 1048576.0 << " MiB";
  return s.str();
}

// "name:port" -> name (brackets kept for IPv6) and port; 80 when absent (browsers leave out
// the default port), -1 when not a number.
std::pair<std::string, int> split_host(const std::string& host) {
  const auto colon = host.rfind(':');
  if (colon == std::string::npos || host.find(']', colon) != std::string::npos) return {host, 80};
  const std::string port = host.substr(colon + 1);
  if (port.empty() || port.size() > 5 ||
      port.find_first_not_of("0123456789") != std::string::npos) {
    return {host, -1};
  }
  return {host.substr(0, colon), std::stoi(port)};
}

bool ip_literal(const std::string& name) {
  if (name.size() > 2 && name.front() == '[' && name.back() == ']') return true;
  return !name.empty() && name.find_first_not_of("0123456789.") == std::string::npos;
}

}  // namespace

struct Studio::Impl {
  StudioOptions options;
  std::string temp;  // the studio's folder; a job's is temp/<n>
  std::size_t next_dir = 0;
  std::mutex dir_mutex;
  httplib::Server server;
  int port = -1;
  std::unique_ptr<JobQueue> jobs;

  explicit Impl(StudioOptions o) : options(std::move(o)) {
    std::string pattern = (std::filesystem::temp_directory_path() / "scribble-studio-XXXXXX");
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw Error("studio", "cannot create a temporary folder in " +
                                std::filesystem::temp_directory_path().string());
    }
    temp = pattern;
    jobs = std::make_unique<JobQueue>(options.queue);
    routes();
  }

  ~Impl() {
    jobs.reset();  // cancels and joins before the folder goes
    std::error_code ignored;
    std::filesystem::remove_all(temp, ignored);
  }

  // Host names this server answers to: the loopback names, the address it listens on, and,
  // listening on every address, any IP literal (rebinding needs a name, not a number).
  bool own_host(const std::string& host) const {
    const auto [name, p] = split_host(host);
    if (p != port) return false;
    if (name == "localhost" || name == "127.0.0.1" || name == "[::1]") return true;
    const std::string& bound = options.host;
    if (name == bound || name == "[" + bound + "]") return true;
    return (bound == "0.0.0.0" || bound == "::") && ip_literal(name);
  }

  httplib::Server::HandlerResponse guard(const httplib::Request& req, httplib::Response& res) {
    res.set_header("X-Content-Type-Options", "nosniff");
    res.set_header("X-Frame-Options", "DENY");
    res.set_header("Referrer-Policy", "no-referrer");
    res.set_header("Cache-Control", "no-store");
    const std::string host = req.get_header_value("Host");
    if (!own_host(host)) {
      refuse(res, 403,
             "host: '" + host + "' is not this server (open http://127.0.0.1:" +
                 std::to_string(port) + "/ instead)");
      res.set_header("Connection", "close");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (req.has_header("Origin")) {
      const std::string origin = req.get_header_value("Origin");
      if (origin.rfind("http://", 0) != 0 || !own_host(origin.substr(7))) {
        refuse(res, 403, "origin: requests from '" + origin + "' are refused");
        res.set_header("Connection", "close");
        return httplib::Server::HandlerResponse::Handled;
      }
    }
    return httplib::Server::HandlerResponse::Unhandled;
  }

  void routes() {
    server.set_payload_max_length(options.max_upload);
    server.set_pre_routing_handler(
        [this](const httplib::Request& req, httplib::Response& res) { return guard(req, res); });
    server.set_error_handler([this](const httplib::Request&, httplib::Response& res) {
      if (!res.body.empty()) return;
      if (res.status == 413) {
        refuse(res, 413,
               "upload: larger than the studio's limit of " + mib(options.max_upload) +
                   " (scribble studio --max-upload)");
      } else {
        refuse(res, res.status, res.status == 404 ? "not found" : "bad request");
      }
    });
    server.set_exception_handler(
        [](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
          std::string what = "unknown";
          try {
            std::rethrow_exception(ep);
          } catch (const std::exception& e) {
            what = e.what();
          } catch (...) {
          }
          refuse(res, 500, "internal error: " + what);
        });
    server.Get("/", [](const httplib::Request&, httplib::Response& res) {
      res.set_header("Content-Security-Policy",
                     "default-src 'self'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; "
                     "img-src 'self' blob: data:; connect-src 'self'; frame-ancestors 'none'");
      res.set_content(
          std::string(reinterpret_cast<const char*>(detail::kStudioPage), detail::kStudioPage_size),
          "text/html; charset=utf-8");
    });
    server.Get("/api/info", [this](const httplib::Request&, httplib::Response& res) {
      nlohmann::json styles = nlohmann::json::array();
      for (const StyleInfo& s : scribble::styles()) {
        styles.push_back({{"name", s.name},
                          {"dots", s.family == StyleFamily::kDots},
                          {"preprocess", s.preprocess}});
      }
      nlohmann::json downloads = nlohmann::json::array();
      for (const ResultFile& f : result_files()) {
        if (f.download) downloads.push_back(f.name);
      }
      reply(res, 200,
            {{"version", SCRIBBLE_VERSION},
             {"styles", styles},
             {"downloads", downloads},
             {"defaults",
              {{"points", RenderOptions{}.stipple.count},
               {"calibrate", CalibrationOptions{}.passes}}},
             {"workers", options.queue.workers},
             {"limits",
              {{"upload_bytes", options.max_upload}, {"max_pixels", options.global.max_pixels}}}});
    });
    server.Get("/api/sample.png", [](const httplib::Request&, httplib::Response& res) {
      res.set_content(std::string(reinterpret_cast<const char*>(detail::kSampleCameraPng),
                                  detail::kSampleCameraPng_size),
                      "image/png");
    });
    server.Post("/api/jobs",
                [this](const httplib::Request& req, httplib::Response& res) { submit(req, res); });
    server.Get(R"(/api/jobs/([0-9a-f]{1,32}))",
               [this](const httplib::Request& req, httplib::Response& res) { status(req, res); });
    server.Get(R"(/api/jobs/([0-9a-f]{1,32})/([a-z]+\.[a-z]+))",
               [this](const httplib::Request& req, httplib::Response& res) { file(req, res); });
    server.Delete(R"(/api/jobs/([0-9a-f]{1,32}))",
                  [this](const httplib::Request& req, httplib::Response& res) {
                    if (!jobs->cancel(req.matches[1])) return refuse(res, 404, "no such job");
                    reply(res, 200, {{"id", req.matches[1]}});
                  });
  }

  void submit(const httplib::Request& req, httplib::Response& res) {
    auto input = std::make_shared<JobInput>();
    input->global = options.global;
    std::string name;  // the photo's name for the command line shown
    try {
      input->request =
          parse_request(req.has_file("options") ? req.get_file_value("options").content : "");
      LoadOptions load;
      load.max_pixels = options.global.max_pixels;
      if (req.has_file("image")) {
        const httplib::MultipartFormData image = req.get_file_value("image");
        name = std::filesystem::path(image.filename).filename().string();
        if (name.empty()) name = "photo.png";
        const std::vector<std::uint8_t> bytes(image.content.begin(), image.content.end());
        input->image = decode_image(bytes, "image", load);
      } else {
        input->image = sample_image(load);
      }
    } catch (const Error& e) {
      return refuse(res, 400, e.what());
    }
    try {
      cli::check_memory(options.global, input->image.width, input->image.height,
                        input->request.options.stipple.count);
    } catch (const Error& e) {
      return refuse(res, 413, e.what());
    }
    {
      std::lock_guard lock(dir_mutex);
      input->dir = temp + "/" + std::to_string(next_dir++);
    }
    const std::string command = command_line(input->request, name, "drawing.svg");
    const std::optional<std::string> id = jobs->submit(render_work(input), command);
    if (!id) {
      return refuse(res, 503,
                    "queue: " + std::to_string(options.queue.max_queued) +
                        " jobs are waiting already; try again when one has finished");
    }
    reply(res, 202, {{"id", *id}, {"command", command}});
  }

  void status(const httplib::Request& req, httplib::Response& res) {
    const std::string id = req.matches[1];
    const std::optional<JobStatus> s = jobs->status(id);
    if (!s) return refuse(res, 404, "no such job (finished jobs are dropped after a while)");
    nlohmann::json body = {
        {"id", id},
        {"state", state_name(s->state)},
        {"stage", s->stage},
        {"progress", s->progress},
        {"error", s->error.empty() ? nlohmann::json() : nlohmann::json(s->error)}};
    if (s->state == JobState::kQueued) body["ahead"] = s->ahead;
    body["command"] = s->command;
    if (s->outcome) body["result"] = nlohmann::json::parse(s->outcome->report);
    reply(res, 200, body);
  }

  void file(const httplib::Request& req, httplib::Response& res) {
    const std::string id = req.matches[1];
    const ResultFile* f = find_result_file(std::string(req.matches[2]));
    if (f == nullptr) return refuse(res, 404, "no such result file");
    const std::optional<JobStatus> s = jobs->status(id);
    if (!s) return refuse(res, 404, "no such job (finished jobs are dropped after a while)");
    if (!s->outcome) {
      return refuse(res, 409, std::string("job is ") + state_name(s->state) + ", not done");
    }
    std::ifstream in(s->outcome->dir + "/" + std::string(f->name), std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    if (!in) return refuse(res, 500, "result file missing");
    if (f->download) {
      res.set_header("Content-Disposition", "attachment; filename=\"" + s->outcome->stem + "." +
                                                std::string(f->name.substr(f->name.find('.') + 1)) +
                                                "\"");
    }
    res.set_content(bytes.str(), std::string(f->content_type));
  }
};

Studio::Studio(StudioOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
Studio::~Studio() { stop(); }

int Studio::bind() {
  const StudioOptions& o = impl_->options;
  const int port = o.port == 0 ? impl_->server.bind_to_any_port(o.host)
                               : (impl_->server.bind_to_port(o.host, o.port) ? o.port : -1);
  if (port < 0) {
    throw Error("studio", "cannot listen on " + o.host + ":" + std::to_string(o.port) +
                              " (in use, or not an address of this machine)");
  }
  impl_->port = port;
  return port;
}

void Studio::run() { impl_->server.listen_after_bind(); }
void Studio::stop() { impl_->server.stop(); }
bool Studio::running() const { return impl_->server.is_running(); }

}  // namespace scribble::studio
