#include "rt_telemetry.hpp"

#include <pthread.h>

#include <csignal>
#include <stdexcept>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>

#include "telemetry/foxglove_channels.hpp"
#include "telemetry/http_response.hpp"
#include "telemetry/http_server.hpp"
#include "telemetry/stream_hub.hpp"

namespace armbench::hw {

namespace net = boost::asio;
namespace http = boost::beast::http;
using nlohmann::json;

namespace {

// Threads created while this lives start with every asynchronous signal blocked: a stop signal
// is then handled by the main thread (the loop's), as signals.hpp describes. The synchronous
// crash signals stay open: blocked, a fault would kill the process without its 0 V handler.
class AsyncSignalsBlocked {
 public:
  AsyncSignalsBlocked() {
    sigset_t all;
    sigfillset(&all);
    for (int s : {SIGSEGV, SIGABRT, SIGFPE, SIGBUS, SIGILL, SIGTRAP, SIGSYS}) sigdelset(&all, s);
    pthread_sigmask(SIG_BLOCK, &all, &previous_);
  }
  ~AsyncSignalsBlocked() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
  AsyncSignalsBlocked(const AsyncSignalsBlocked&) = delete;
  AsyncSignalsBlocked& operator=(const AsyncSignalsBlocked&) = delete;

 private:
  sigset_t previous_{};
};

std::uint64_t wall_clock_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count());
}

}  // namespace

struct RtTelemetry::Server {
  net::io_context ioc{1};
  net::executor_work_guard<net::io_context::executor_type> work = net::make_work_guard(ioc);
  telemetry::StreamHub hub;
  std::unique_ptr<telemetry::HttpServer> http;
  std::thread thread;

  Server(const TelemetryOptions& o, RtTelemetry& owner) : hub(o.queue_limit, o.client_limit) {
    boost::system::error_code ec;
    const auto address = net::ip::make_address(o.bind, ec);
    if (ec) throw std::invalid_argument("--telemetry-bind '" + o.bind + "' is not an IP address");
    auto handler = [&owner](const telemetry::Request& req) { return owner_handle(owner, req); };
    const std::string session = std::to_string(wall_clock_ns());
    try {
      http = std::make_unique<telemetry::HttpServer>(
          ioc, net::ip::tcp::endpoint{address, o.port},
          telemetry::ServerContext{handler, hub, o.token, {"armbench-rt", session, 200.0}});
    } catch (const boost::system::system_error& e) {
      throw std::invalid_argument("--telemetry-port: cannot listen on " + o.bind + ":" + std::to_string(o.port) + ": " +
                                  e.code().message());
    }
  }

  static telemetry::Response owner_handle(RtTelemetry& owner, const telemetry::Request& req);
};

telemetry::Response RtTelemetry::Server::owner_handle(RtTelemetry& owner, const telemetry::Request& req) {
  const std::string_view target(req.target().data(), req.target().size());
  const std::string_view path = target.substr(0, target.find('?'));
  if (path == "/api/status") {
    if (req.method() != http::verb::get)
      return telemetry::json_response(req, http::status::method_not_allowed, telemetry::error_body("GET"));
    return telemetry::json_response(req, http::status::ok, owner.status());
  }
  if (path == "/api/run") {
    if (req.method() != http::verb::post)
      return telemetry::json_response(req, http::status::method_not_allowed, telemetry::error_body("POST"));
    return owner.offer_run(req);
  }
  return telemetry::json_response(req, http::status::not_found, telemetry::error_body("no such endpoint"));
}

telemetry::Response RtTelemetry::offer_run(const telemetry::Request& req) {
  NextRunGate* gate = gate_.load();
  if (gate == nullptr) {
    const std::string reason = running_.load() ? kRunInProgress
                                               : "this armbench-rt process runs the case of its command line; with "
                                                 "--telemetry-hold it takes the next run from a client";
    return telemetry::json_response(req, http::status::conflict, telemetry::error_body(reason));
  }
  const json body = req.body().empty() ? json::object() : json::parse(req.body(), nullptr, false);
  if (body.is_discarded())
    return telemetry::json_response(req, http::status::bad_request, telemetry::error_body("malformed JSON"));
  try {
    return telemetry::json_response(req, http::status::ok, gate->offer(body));
  } catch (const RunRefused& e) {
    return telemetry::json_response(req, static_cast<http::status>(e.status()),
                                    telemetry::error_body(e.what(), e.field()));
  }
}

RtTelemetry::RtTelemetry(const TelemetryOptions& options)
    : ring_(options.ring_capacity),
      server_(std::make_unique<Server>(options, *this)),
      port_(server_->http->port()),
      publisher_(server_->hub) {
  const AsyncSignalsBlocked blocked;
  server_->thread = std::thread([this] { server_->ioc.run(); });
  drain_thread_ = std::thread([this] { drain_loop(); });
}

RtTelemetry::~RtTelemetry() {
  quit_ = true;
  if (drain_thread_.joinable()) drain_thread_.join();
  std::this_thread::sleep_for(kFlushGrace);  // the clients' queues: the final status and metrics
  net::post(server_->ioc, [s = server_.get()] { s->http->close(); });
  server_->work.reset();
  server_->ioc.stop();
  if (server_->thread.joinable()) server_->thread.join();
}

void RtTelemetry::drain_loop() {
  auto next_status = std::chrono::steady_clock::now();
  while (!quit_.load()) {
    drain_once();
    if (std::chrono::steady_clock::now() >= next_status) {
      publish_status();
      next_status += std::chrono::milliseconds(500);
    }
    std::this_thread::sleep_for(kDrainPeriod);
  }
  drain_once();
}

void RtTelemetry::drain_once() {
  telemetry::LiveSample s;
  std::lock_guard<std::mutex> lock(mutex_);
  while (ring_.try_pop(s)) publisher_.publish(s);
}

void RtTelemetry::run_starting(TelemetryRun run) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    run_ = run;
    publisher_.begin(std::move(run), wall_clock_ns());
    state_ = "running";
    message_.clear();
    ring_dropped_at_start_ = ring_.dropped();
    running_ = true;
  }
  publish_status();
}

void RtTelemetry::run_ended(const std::string& state, const std::string& message,
                            const std::vector<experiment::MetricsRow>& rows) {
  drain_once();  // what the loop pushed last, before the final rows
  {
    std::lock_guard<std::mutex> lock(mutex_);
    state_ = state;
    message_ = message;
    running_ = false;
    if (!rows.empty())
      server_->hub.publish(telemetry::Channel::cycle_metrics,
                           publisher_.timestamp_ns(publisher_.counters().simulated_s),
                           telemetry::cycle_metrics_payload(run_.controller, 1, rows));
  }
  publish_status();
}

json RtTelemetry::status_locked() const {
  const PublisherCounters& c = publisher_.counters();
  json j = {{"state", state_},
            {"dropped", server_->hub.dropped()},
            {"ring_dropped", ring_.dropped() - ring_dropped_at_start_},
            {"speed", 1.0},
            {"stream_rate_hz", run_.period_s > 0 ? 1.0 / run_.period_s : 0.0}};
  if (state_ == "idle") return j;
  j.update({{"case", run_.case_name},
            {"run_id", run_.case_name + "/" + run_.controller},
            {"controllers", {run_.controller}},
            {"simulated_s", c.simulated_s},
            {"wall_s", c.simulated_s},
            {"execution_max_us", c.execution_max_us},
            {"overruns", c.overruns},
            {"output", run_.out},
            {"message", message_}});
  return j;
}

json RtTelemetry::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_locked();
}

void RtTelemetry::publish_status() {
  std::lock_guard<std::mutex> lock(mutex_);
  server_->hub.publish(telemetry::Channel::run_status, wall_clock_ns(), status_locked().dump());
}

}  // namespace armbench::hw
