// The ROS 1 system interface: `--backend ros:MAPPING.json` (docs/ros.md). A roscpp node that
// turns signals into published messages and service calls, binds a setting action's external
// variables from a service response or the next message on a reply topic, and turns the
// messages of subscribed topics into exogenous events — all as the mapping file says.
//
// Threads: roscpp's own threads do the networking; one AsyncSpinner thread runs the
// subscription callbacks (reply topics and event topics), which only fill queues under a
// mutex. execute() runs on the interpreter's thread and waits with timeouts; a service call
// runs on a thread of its own so that a service that never answers cannot hang the
// interpreter (the thread is joined at shutdown, after ros::shutdown() dropped its
// connection).

#include <arpa/inet.h>
#include <fcntl.h>
#include <geometry_msgs/Point.h>
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Pose2D.h>
#include <geometry_msgs/Twist.h>
#include <geometry_msgs/Vector3.h>
#include <netdb.h>
#include <poll.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Empty.h>
#include <std_msgs/Float32.h>
#include <std_msgs/Float64.h>
#include <std_msgs/Int32.h>
#include <std_msgs/Int64.h>
#include <std_msgs/String.h>
#include <std_srvs/Empty.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <charconv>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include "mapping.hpp"
#include "yagi/runtime/system_interface.hpp"

namespace yagi::ros_plugin {

namespace {

using runtime::ExogenousEvent;
using runtime::SignalRequest;
using runtime::SignalResult;

// ---- Fields <-> roscpp messages --------------------------------------------------------

/// Reads a typed message into Fields.
struct Reader {
  Fields fields;

  void text(const char* name, const std::string& value) { fields[name] = value; }
  void boolean(const char* name, const uint8_t& value) { fields[name] = value ? "true" : "false"; }
  template <class T>
  void integer(const char* name, const T& value) {
    fields[name] = std::to_string(value);
  }
  template <class T>
  void real(const char* name, const T& value) {
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    fields[name] = std::string(buffer, result.ptr);
  }
};

/// Writes Fields (already checked against the catalog's kinds) into a typed message; fields
/// that are absent keep their zero value. Throws std::runtime_error on a value out of range.
struct Writer {
  const Fields& fields;

  const std::string* find(const char* name) const {
    const auto found = fields.find(name);
    return found == fields.end() ? nullptr : &found->second;
  }
  void text(const char* name, std::string& out) const {
    if (const std::string* value = find(name)) out = *value;
  }
  void boolean(const char* name, uint8_t& out) const {
    if (const std::string* value = find(name)) out = *value == "true" || *value == "1" ? 1 : 0;
  }
  template <class T>
  void integer(const char* name, T& out) const {
    const std::string* value = find(name);
    if (value == nullptr) return;
    const auto [next, error] = std::from_chars(value->data(), value->data() + value->size(), out);
    if (error != std::errc() || next != value->data() + value->size()) {
      throw std::runtime_error(std::string("field '") + name + "': '" + *value +
                               "' is out of range");
    }
  }
  template <class T>
  void real(const char* name, T& out) const {
    const std::string* value = find(name);
    if (value == nullptr) return;
    double number = 0;
    std::from_chars(value->data(), value->data() + value->size(), number);
    out = static_cast<T>(number);
  }
};

// One `visit` per supported type, used in both directions. The field names are the catalog's
// (message_catalog.cpp); the message test checks that both agree.
template <class V, class M>
void visit_data_text(V& v, M& m) {
  v.text("data", m.data);
}
template <class V>
void visit(V& v, std_msgs::String& m) {
  visit_data_text(v, m);
}
template <class V>
void visit(V& v, std_msgs::Bool& m) {
  v.boolean("data", m.data);
}
template <class V>
void visit(V& v, std_msgs::Int32& m) {
  v.integer("data", m.data);
}
template <class V>
void visit(V& v, std_msgs::Int64& m) {
  v.integer("data", m.data);
}
template <class V>
void visit(V& v, std_msgs::Float32& m) {
  v.real("data", m.data);
}
template <class V>
void visit(V& v, std_msgs::Float64& m) {
  v.real("data", m.data);
}
template <class V>
void visit(V&, std_msgs::Empty&) {}
template <class V, class M>
void visit_xyz(V& v, M& m, const std::string& prefix) {
  // The names must outlive the call: Reader and Writer take const char*.
  const std::string x = prefix + "x", y = prefix + "y", z = prefix + "z";
  v.real(x.c_str(), m.x);
  v.real(y.c_str(), m.y);
  v.real(z.c_str(), m.z);
}
template <class V>
void visit(V& v, geometry_msgs::Point& m) {
  visit_xyz(v, m, "");
}
template <class V>
void visit(V& v, geometry_msgs::Vector3& m) {
  visit_xyz(v, m, "");
}
template <class V>
void visit(V& v, geometry_msgs::Pose2D& m) {
  v.real("x", m.x);
  v.real("y", m.y);
  v.real("theta", m.theta);
}
template <class V>
void visit(V& v, geometry_msgs::Twist& m) {
  visit_xyz(v, m.linear, "linear.");
  visit_xyz(v, m.angular, "angular.");
}
template <class V>
void visit(V& v, geometry_msgs::Pose& m) {
  visit_xyz(v, m.position, "position.");
  visit_xyz(v, m.orientation, "orientation.");
  v.real("orientation.w", m.orientation.w);
}
template <class V>
void visit(V&, std_srvs::TriggerRequest&) {}
template <class V>
void visit(V& v, std_srvs::TriggerResponse& m) {
  v.boolean("success", m.success);
  v.text("message", m.message);
}
template <class V>
void visit(V& v, std_srvs::SetBoolRequest& m) {
  v.boolean("data", m.data);
}
template <class V>
void visit(V& v, std_srvs::SetBoolResponse& m) {
  v.boolean("success", m.success);
  v.text("message", m.message);
}
template <class V>
void visit(V&, std_srvs::EmptyRequest&) {}
template <class V>
void visit(V&, std_srvs::EmptyResponse&) {}

template <class M>
Fields to_fields(M message) {
  Reader reader;
  visit(reader, message);
  return reader.fields;
}

template <class M>
M from_fields(const Fields& fields) {
  M message;
  Writer writer{fields};
  visit(writer, message);
  return message;
}

using MessageCallback = std::function<void(const Fields&)>;

/// What the plug-in does with one message type.
struct TopicOps {
  ros::Publisher (*advertise)(ros::NodeHandle& node, const std::string& topic);
  void (*publish)(const ros::Publisher& publisher, const Fields& fields);
  ros::Subscriber (*subscribe)(ros::NodeHandle& node, const std::string& topic,
                               MessageCallback callback);
};

template <class M>
TopicOps topic_ops() {
  return TopicOps{
      [](ros::NodeHandle& node, const std::string& topic) { return node.advertise<M>(topic, 10); },
      [](const ros::Publisher& publisher, const Fields& fields) {
        publisher.publish(from_fields<M>(fields));
      },
      [](ros::NodeHandle& node, const std::string& topic, MessageCallback callback) {
        const boost::function<void(const boost::shared_ptr<M const>&)> handler =
            [callback](const boost::shared_ptr<M const>& message) {
              callback(to_fields(*message));
            };
        return node.subscribe<M>(topic, 100, handler);
      }};
}

const TopicOps& ops_for(const MessageInfo& type) {
  static const std::map<std::string, TopicOps> table = {
      {"std_msgs/String", topic_ops<std_msgs::String>()},
      {"std_msgs/Bool", topic_ops<std_msgs::Bool>()},
      {"std_msgs/Int32", topic_ops<std_msgs::Int32>()},
      {"std_msgs/Int64", topic_ops<std_msgs::Int64>()},
      {"std_msgs/Float32", topic_ops<std_msgs::Float32>()},
      {"std_msgs/Float64", topic_ops<std_msgs::Float64>()},
      {"std_msgs/Empty", topic_ops<std_msgs::Empty>()},
      {"geometry_msgs/Point", topic_ops<geometry_msgs::Point>()},
      {"geometry_msgs/Vector3", topic_ops<geometry_msgs::Vector3>()},
      {"geometry_msgs/Pose2D", topic_ops<geometry_msgs::Pose2D>()},
      {"geometry_msgs/Twist", topic_ops<geometry_msgs::Twist>()},
      {"geometry_msgs/Pose", topic_ops<geometry_msgs::Pose>()},
  };
  const auto found = table.find(type.type);
  if (found == table.end()) throw std::logic_error("no roscpp binding for " + type.type);
  return found->second;
}

/// Calls a service (blocking); false when the call failed (no server, dropped connection,
/// the server's callback returned false).
using ServiceCall = bool (*)(const std::string& service, const Fields& request, Fields& response);

template <class S>
bool call_service(const std::string& service, const Fields& request, Fields& response) {
  S call;
  call.request = from_fields<typename S::Request>(request);
  if (!ros::service::call(service, call)) return false;
  response = to_fields(call.response);
  return true;
}

ServiceCall call_for(const ServiceInfo& type) {
  static const std::map<std::string, ServiceCall> table = {
      {"std_srvs/Trigger", &call_service<std_srvs::Trigger>},
      {"std_srvs/SetBool", &call_service<std_srvs::SetBool>},
      {"std_srvs/Empty", &call_service<std_srvs::Empty>},
  };
  const auto found = table.find(type.type);
  if (found == table.end()) throw std::logic_error("no roscpp binding for " + type.type);
  return found->second;
}

// ---- the master, checked before roscpp gets to wait for it -----------------------------

/// "http://HOST:PORT/" → host and port; throws on anything else.
std::pair<std::string, std::string> split_master_uri(const std::string& uri) {
  std::string rest = uri;
  if (rest.compare(0, 7, "http://") == 0) rest = rest.substr(7);
  if (const size_t slash = rest.find('/'); slash != std::string::npos) rest.resize(slash);
  const size_t colon = rest.rfind(':');
  if (rest.empty() || colon == std::string::npos || colon == 0 || colon + 1 == rest.size()) {
    throw std::runtime_error("ros: bad master URI '" + uri + "' (expected http://HOST:PORT)");
  }
  return {rest.substr(0, colon), rest.substr(colon + 1)};
}

/// Whether a TCP connection to the master opens within `seconds`; else why not.
bool master_reachable(const std::string& uri, double seconds, std::string& reason) {
  const auto [host, port] = split_master_uri(uri);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* addresses = nullptr;
  if (const int error = getaddrinfo(host.c_str(), port.c_str(), &hints, &addresses); error != 0) {
    reason = std::string("cannot resolve '") + host + "': " + gai_strerror(error);
    return false;
  }
  reason = "no address";
  bool connected = false;
  for (addrinfo* address = addresses; address != nullptr && !connected;
       address = address->ai_next) {
    const int fd = socket(address->ai_family, address->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC,
                          address->ai_protocol);
    if (fd < 0) continue;
    if (connect(fd, address->ai_addr, address->ai_addrlen) == 0) {
      connected = true;
    } else if (errno == EINPROGRESS) {
      pollfd waiting{fd, POLLOUT, 0};
      const int ready = poll(&waiting, 1, static_cast<int>(seconds * 1000));
      int error = 0;
      socklen_t length = sizeof error;
      if (ready == 1 && getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &length) == 0 && error == 0) {
        connected = true;
      } else {
        reason = ready == 0 ? "no answer within " + std::to_string(seconds).substr(0, 4) + " s"
                            : std::strerror(error != 0 ? error : errno);
      }
    } else {
      reason = std::strerror(errno);
    }
    close(fd);
  }
  freeaddrinfo(addresses);
  return connected;
}

std::string seconds_text(double seconds) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", seconds);
  return buffer;
}

SignalResult failure(std::string message) { return SignalResult{false, std::move(message), {}}; }

/// One live ROS backend per process: roscpp's node is process-wide.
std::atomic<bool> g_active{false};

// ---- the backend ------------------------------------------------------------------------

/// The next message on a reply topic after the wait was armed.
struct ReplyWait {
  std::mutex mutex;
  std::condition_variable arrived;
  bool armed = false;
  std::optional<Fields> message;
};

/// A service call on its own thread.
struct PendingCall {
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  bool ok = false;
  Fields response;
};

class RosRobot : public runtime::SystemInterface {
 public:
  explicit RosRobot(const std::string& config) {
    if (config.empty()) throw std::runtime_error("ros: no mapping file given (ros:MAPPING.json)");
    mapping_ = load_mapping(config);
    if (g_active.exchange(true)) {
      throw std::runtime_error("ros: a ROS backend is already running in this process");
    }
    try {
      start();
    } catch (...) {
      stop();
      throw;
    }
  }

  ~RosRobot() override { stop(); }
  RosRobot(const RosRobot&) = delete;
  RosRobot& operator=(const RosRobot&) = delete;

  SignalResult execute(const SignalRequest& request) override {
    const std::string signal = request.signal;
    std::smatch groups;
    const SignalRule* rule = find_rule(mapping_, signal, groups);
    if (rule == nullptr) {
      if (mapping_.unmatched_fails || !request.externals.empty()) {
        return failure("ros: no rule of the mapping matches signal '" + signal + "'");
      }
      return {};
    }
    const Bindings* bind = rule->call    ? &rule->call->bind
                           : rule->reply ? &rule->reply->bind
                                         : nullptr;
    for (const std::string& variable : request.externals) {
      if (bind == nullptr || !std::any_of(bind->begin(), bind->end(), [&](const auto& binding) {
            return binding.first == variable;
          })) {
        return failure("ros: " + rule->where + " (matching '" + signal + "') binds no " + variable +
                       " for the setting action " + request.action);
      }
    }
    if (rule->sleep > 0) std::this_thread::sleep_for(std::chrono::duration<double>(rule->sleep));
    if (rule->call) return call(*rule->call, rule->where, signal, groups, request);
    std::shared_ptr<ReplyWait> wait;
    if (rule->reply) {
      wait = replies_.at(rule->reply->topic);
      const std::lock_guard lock(wait->mutex);
      wait->armed = true;
      wait->message.reset();
    }
    if (rule->reply && rule->publish) {
      // A reply published before our subscription connected to its publisher would be lost.
      wait_for_publishers(reply_subscribers_.at(rule->reply->topic),
                          rule->publish->wait_for_subscribers);
    }
    if (rule->publish) {
      const PublishRule& publish = *rule->publish;
      try {
        const Fields fields = expand_fields(publish.fields, *publish.type, groups);
        const ros::Publisher& publisher = publishers_.at(publish.topic);
        wait_for_subscribers(publisher, publish.wait_for_subscribers);
        ops_for(*publish.type).publish(publisher, fields);
      } catch (const std::exception& error) {
        if (wait) disarm(*wait);
        return failure("ros: signal '" + signal + "' (" + rule->where +
                       ".publish): " + error.what());
      }
    }
    if (!rule->reply) return {};
    const ReplyRule& reply = *rule->reply;
    std::optional<Fields> message;
    {
      std::unique_lock lock(wait->mutex);
      wait->arrived.wait_for(lock, std::chrono::duration<double>(reply.timeout),
                             [&] { return wait->message.has_value(); });
      message = std::move(wait->message);
      wait->armed = false;
      wait->message.reset();
    }
    if (!message) {
      return failure("ros: no message on " + reply.topic + " within " +
                     seconds_text(reply.timeout) + " s after signal '" + signal + "' (" +
                     rule->where + ".reply)" + type_hint(reply.topic, *reply.type));
    }
    return bind_result(reply.bind, *message, request, "reply on " + reply.topic);
  }

  std::vector<ExogenousEvent> poll_events(uint64_t /*step*/) override {
    const std::lock_guard lock(events_mutex_);
    return std::exchange(events_, {});
  }

 private:
  void start() {
    const char* environment = std::getenv("ROS_MASTER_URI");
    const std::string uri = mapping_.master_uri      ? *mapping_.master_uri
                            : environment != nullptr ? environment
                                                     : "";
    if (uri.empty()) {
      throw std::runtime_error(
          "ros: ROS_MASTER_URI is not set and the mapping gives no master_uri");
    }
    std::string reason;
    if (!master_reachable(uri, mapping_.master_timeout, reason)) {
      throw std::runtime_error("ros: no ROS master at " + uri + " (" + reason +
                               "); start one with roscore or rosmaster, or set ROS_MASTER_URI");
    }
    ros::M_string remappings;
    if (mapping_.master_uri) remappings["__master"] = *mapping_.master_uri;
    ros::init(remappings, mapping_.node,
              ros::init_options::NoSigintHandler | ros::init_options::AnonymousName |
                  ros::init_options::NoRosout);
    // Bounds every later call to the master (roscpp retries for ever by default).
    ros::master::setRetryTimeout(ros::WallDuration(mapping_.master_timeout));
    if (!ros::master::check()) {
      throw std::runtime_error("ros: the ROS master at " + uri + " does not answer");
    }
    node_ = std::make_unique<ros::NodeHandle>();
    std::map<std::string, const MessageInfo*> published;
    std::map<std::string, const MessageInfo*> replied;
    const auto same_type = [](std::map<std::string, const MessageInfo*>& seen,
                              const std::string& topic, const MessageInfo* type,
                              const std::string& where) {
      const auto [entry, fresh] = seen.emplace(topic, type);
      if (!fresh && entry->second != type) {
        throw std::runtime_error("ros: " + where + ": topic " + topic + " is used as " +
                                 type->type + " here and as " + entry->second->type +
                                 " by an earlier rule");
      }
      return fresh;
    };
    for (const SignalRule& rule : mapping_.signals) {
      if (rule.publish &&
          same_type(published, rule.publish->topic, rule.publish->type, rule.where)) {
        publishers_[rule.publish->topic] =
            ops_for(*rule.publish->type).advertise(*node_, rule.publish->topic);
      }
      if (rule.reply && same_type(replied, rule.reply->topic, rule.reply->type, rule.where)) {
        auto wait = std::make_shared<ReplyWait>();
        replies_[rule.reply->topic] = wait;
        reply_subscribers_[rule.reply->topic] =
            ops_for(*rule.reply->type)
                .subscribe(*node_, rule.reply->topic, [wait](const Fields& m) {
                  const std::lock_guard lock(wait->mutex);
                  if (wait->armed && !wait->message) {
                    wait->message = m;
                    wait->arrived.notify_all();
                  }
                });
      }
    }
    for (const EventRule& rule : mapping_.events) {
      subscribers_.push_back(
          ops_for(*rule.type).subscribe(*node_, rule.topic, [this, &rule](const Fields& message) {
            on_event(rule, message);
          }));
    }
    spinner_ = std::make_unique<ros::AsyncSpinner>(1);
    spinner_->start();
    connect_to_publishers();
  }

  /// Waits (at most master_timeout) until every subscribed topic that somebody publishes
  /// with our type is connected, so that events and replies published right after start-up
  /// are not lost. (A publisher of another type is refused by roscpp: no use waiting.)
  void connect_to_publishers() {
    ros::master::V_TopicInfo topics;
    if (!ros::master::getTopics(topics)) return;
    std::vector<const ros::Subscriber*> waiting;
    const auto published = [&](const std::string& topic, const MessageInfo& type) {
      const std::string resolved = ros::names::resolve(topic);
      return std::any_of(topics.begin(), topics.end(), [&](const ros::master::TopicInfo& info) {
        return info.name == resolved && info.datatype == type.type;
      });
    };
    for (size_t i = 0; i < mapping_.events.size(); ++i) {
      const EventRule& rule = mapping_.events[i];
      if (published(rule.topic, *rule.type)) waiting.push_back(&subscribers_[i]);
    }
    for (const SignalRule& rule : mapping_.signals) {
      if (rule.reply && published(rule.reply->topic, *rule.reply->type)) {
        waiting.push_back(&reply_subscribers_.at(rule.reply->topic));
      }
    }
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(mapping_.master_timeout);
    for (const ros::Subscriber* subscriber : waiting) {
      while (subscriber->getNumPublishers() == 0 && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    }
  }

  static void wait_for_publishers(const ros::Subscriber& subscriber, double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (subscriber.getNumPublishers() == 0 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }

  void stop() {
    if (spinner_) spinner_->stop();
    subscribers_.clear();
    reply_subscribers_.clear();
    publishers_.clear();
    node_.reset();
    if (ros::isInitialized()) ros::shutdown();
    // A call that timed out returns once shutdown dropped its connection.
    for (std::thread& thread : calls_) {
      if (thread.joinable()) thread.join();
    }
    calls_.clear();
    spinner_.reset();
    g_active = false;
  }

  static void disarm(ReplyWait& wait) {
    const std::lock_guard lock(wait.mutex);
    wait.armed = false;
    wait.message.reset();
  }

  static void wait_for_subscribers(const ros::Publisher& publisher, double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (publisher.getNumSubscribers() == 0 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }

  /// For a reply that never came: says so when the topic is published with another type
  /// (roscpp refuses such a connection, so its messages never arrive).
  static std::string type_hint(const std::string& topic, const MessageInfo& expected) {
    ros::master::V_TopicInfo topics;
    if (!ros::master::getTopics(topics)) return "";
    const std::string resolved = ros::names::resolve(topic);
    for (const ros::master::TopicInfo& info : topics) {
      if (info.name == resolved && info.datatype != expected.type) {
        return "; the topic is published as " + info.datatype + ", not " + expected.type;
      }
    }
    return "";
  }

  SignalResult call(const CallRule& rule, const std::string& where, const std::string& signal,
                    const std::smatch& groups, const SignalRequest& request) {
    const std::string context =
        "service " + rule.service + " (signal '" + signal + "', " + where + ".call)";
    Fields fields;
    try {
      fields = expand_fields(rule.fields, rule.type->request, groups);
    } catch (const std::exception& error) {
      return failure("ros: " + context + ": " + error.what());
    }
    if (!ros::master::check()) return failure("ros: " + context + ": the ROS master is gone");
    if (!ros::service::exists(rule.service, false)) {
      return failure("ros: " + context + " does not exist (no node advertises it)");
    }
    auto pending = std::make_shared<PendingCall>();
    const ServiceCall function = call_for(*rule.type);
    calls_.emplace_back([pending, function, service = rule.service, fields] {
      Fields response;
      const bool ok = function(service, fields, response);
      const std::lock_guard lock(pending->mutex);
      pending->ok = ok;
      pending->response = std::move(response);
      pending->done = true;
      pending->finished.notify_all();
    });
    {
      std::unique_lock lock(pending->mutex);
      if (!pending->finished.wait_for(lock, std::chrono::duration<double>(rule.timeout),
                                      [&] { return pending->done; })) {
        // The thread stays blocked in roscpp until the connection drops (at the latest at
        // shutdown); it is joined then.
        return failure("ros: " + context + " did not answer within " + seconds_text(rule.timeout) +
                       " s");
      }
    }
    calls_.back().join();
    calls_.pop_back();
    if (!pending->ok) {
      return failure("ros: " + context + " failed (the server reported an error or went away)");
    }
    if (rule.require_success && pending->response["success"] != "true") {
      return failure("ros: " + context +
                     " answered success = false: " + pending->response["message"]);
    }
    return bind_result(rule.bind, pending->response, request, "response of " + rule.service);
  }

  static SignalResult bind_result(const Bindings& bind, const Fields& message,
                                  const SignalRequest& request, const std::string& what) {
    SignalResult result;
    for (const auto& [variable, source] : bind) {
      if (std::find(request.externals.begin(), request.externals.end(), variable) ==
          request.externals.end()) {
        continue;  // bound by the mapping but not declared by this action
      }
      try {
        result.bindings[variable] = read_field(source, message);
      } catch (const std::exception& error) {
        return failure("ros: malformed " + what + " to signal '" + request.signal +
                       "': " + variable + " from '" + source.text() + "': " + error.what());
      }
    }
    return result;
  }

  void on_event(const EventRule& rule, const Fields& message) {
    ExogenousEvent event;
    event.name = rule.event;
    event.positional = rule.positional;
    try {
      for (const auto& [parameter, source] : rule.by_name) {
        event.by_name.emplace_back(parameter, read_field(source, message));
      }
      for (const FieldSource& source : rule.by_position) {
        event.by_position.push_back(read_field(source, message));
      }
    } catch (const std::exception& error) {
      std::cerr << "yagi: ros: ignoring a message on " << rule.topic << " (" << rule.where
                << "): " << error.what() << '\n';
      return;
    }
    const std::lock_guard lock(events_mutex_);
    events_.push_back(std::move(event));
  }

  Mapping mapping_;
  std::unique_ptr<ros::NodeHandle> node_;
  std::map<std::string, ros::Publisher> publishers_;
  std::map<std::string, std::shared_ptr<ReplyWait>> replies_;
  std::vector<ros::Subscriber> subscribers_;  // of the event topics
  std::map<std::string, ros::Subscriber> reply_subscribers_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
  std::vector<std::thread> calls_;
  std::mutex events_mutex_;
  std::vector<ExogenousEvent> events_;
};

}  // namespace

}  // namespace yagi::ros_plugin

// The one exported symbol. No exception may cross the C boundary: report it in `error`.
extern "C" __attribute__((visibility("default"))) yagi::runtime::SystemInterface*
yagi_create_system_interface(const char* config, char* error, unsigned error_size) {
  try {
    return new yagi::ros_plugin::RosRobot(config != nullptr ? config : "");
  } catch (const std::exception& exception) {
    if (error != nullptr && error_size > 0)
      std::snprintf(error, error_size, "%s", exception.what());
    return nullptr;
  }
}

static_assert(
    std::is_same_v<decltype(&yagi_create_system_interface), yagi_create_system_interface_fn>);
