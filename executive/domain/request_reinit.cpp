#include "executive/domain/request_reinit.hpp"

#include <stdexcept>

#include "executive/bt/nodes/port_value.hpp"

namespace hero::bt::domain {

mobility::ReinitSelection parseReinitSelection(const std::string& text) {
  mobility::ReinitSelection s;
  s.failed = false;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    const std::size_t end = comma == std::string::npos ? text.size() : comma;
    std::size_t a = begin;
    std::size_t b = end;
    while (a < b && text[a] == ' ') ++a;
    while (b > a && text[b - 1] == ' ') --b;
    if (a == b) {
      throw std::invalid_argument("streams '" + text +
                                  "': expected 'failed' and/or stream names separated by commas");
    }
    const std::string name = text.substr(a, b - a);
    if (name == "failed") {
      s.failed = true;
    } else {
      s.names.push_back(name);
    }
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return s;
}

RequestReinit::RequestReinit(NodeConfig config, mobility::ReinitRequester* requester)
    : SyncActionNode(std::move(config)),
      requester_(requester),
      streams_(input<std::string>("streams")),
      count_in_(input<std::int64_t>("count")),
      count_out_(output<std::int64_t>("count")) {}

PortList RequestReinit::ports() {
  return {InputPort<std::string>(
              "streams",
              "which streams: 'failed' (every stream not Healthy), stream names separated by "
              "commas, or both ('failed,lio')",
              "failed"),
          BidirectionalPort<std::int64_t>(
              "count", "a counter incremented by each request (optional; unset counts from 0)")};
}

void RequestReinit::finishBuild() {
  if (streams_.isLiteral()) literal_ = parseReinitSelection(*streams_.get());
}

NodeStatus RequestReinit::onTick() {
  try {
    if (streams_.isLiteral()) {
      requester_->requestReinit(literal_);
    } else {
      requester_->requestReinit(parseReinitSelection(detail::required(streams_, *this, "streams")));
    }
  } catch (const std::invalid_argument& e) {
    throw TickError("node '" + path() + "' (" + id() + "): " + e.what());
  }
  if (count_out_.bound()) count_out_.set(count_in_.get().value_or(0) + 1);
  return NodeStatus::Success;
}

}  // namespace hero::bt::domain
