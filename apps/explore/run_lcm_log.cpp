#include "apps/explore/run_lcm_log.hpp"

#include <hero_lcm/bt_event_t.hpp>
#include <hero_lcm/hero_state_t.hpp>
#include <hero_lcm/imu_t.hpp>
#include <hero_lcm/odometry_t.hpp>
#include <hero_lcm/reinit_request_t.hpp>
#include <hero_lcm/resiliency_event_t.hpp>
#include <lcm/lcm-cpp.hpp>

#include <stdexcept>
#include <utility>

#include "estimation/lcm_edge/edge_channels.hpp"
#include "estimation/lcm_edge/lcm_conversions.hpp"

namespace hero::explore {

struct RunLcmLog::Impl {
  Impl(const std::filesystem::path& p, std::vector<std::string> names)
      : path(p.string()), file(path, "w"), stream_names(std::move(names)) {
    if (!file.good()) throw std::runtime_error("cannot write the LCM log '" + path + "'");
    for (const std::string& name : stream_names) {
      odometry_channels.push_back(channels.odometryChannel(name));
    }
  }

  // Encodes `msg` and appends it on `channel` at utime_us.
  template <typename Message>
  void write(const std::string& channel, TimeUs utime_us, const Message& msg) {
    const int size = msg.getEncodedSize();
    buffer.resize(static_cast<std::size_t>(size));
    if (msg.encode(buffer.data(), 0, size) != size) {
      throw std::runtime_error("LCM log '" + path + "': cannot encode a message for " + channel);
    }
    lcm::LogEvent e{};
    e.timestamp = utime_us;
    e.channel = channel;
    e.datalen = size;
    e.data = buffer.data();
    if (file.writeEvent(&e) != 0) {
      throw std::runtime_error("LCM log '" + path + "': write failed");
    }
    ++messages;
  }

  std::string path;
  lcm::LogFile file;
  std::vector<std::string> stream_names;
  estimation::EdgeChannels channels;
  std::vector<std::string> odometry_channels;
  std::vector<unsigned char> buffer;
  std::size_t messages = 0;
  hero_lcm::odometry_t odometry;
  hero_lcm::imu_t imu;
  hero_lcm::hero_state_t state;
  hero_lcm::resiliency_event_t event;
  hero_lcm::reinit_request_t reinit;
  hero_lcm::bt_event_t bt;
};

RunLcmLog::RunLcmLog(const std::filesystem::path& path, std::vector<std::string> stream_names)
    : impl_(std::make_unique<Impl>(path, std::move(stream_names))) {}
RunLcmLog::~RunLcmLog() = default;

void RunLcmLog::odometry(int stream, const estimation::OdometrySample& sample, TimeUs now_us) {
  estimation::toLcm(sample, impl_->odometry);
  impl_->write(impl_->odometry_channels.at(static_cast<std::size_t>(stream)), now_us,
               impl_->odometry);
}

void RunLcmLog::imu(const estimation::ImuSample& sample) {
  estimation::toLcm(sample, impl_->imu);
  impl_->write(impl_->channels.imu, sample.stamp_us, impl_->imu);
}

void RunLcmLog::state(const estimation::HeroState& state, TimeUs now_us) {
  estimation::toLcm(state, impl_->stream_names, impl_->state);
  impl_->write(impl_->channels.state, now_us, impl_->state);
}

void RunLcmLog::event(const estimation::ResiliencyEvent& event) {
  estimation::toLcm(event, impl_->event);
  impl_->write(impl_->channels.events, event.stamp_us, impl_->event);
}

void RunLcmLog::reinit(const estimation::ReinitRequest& request) {
  estimation::toLcm(request, impl_->reinit);
  impl_->write(impl_->channels.reinit, request.stamp_us, impl_->reinit);
}

void RunLcmLog::btTransition(TimeUs now_us, std::uint16_t uid, const std::string& type,
                             const std::string& name, const std::string& path, bt::NodeStatus from,
                             bt::NodeStatus to) {
  hero_lcm::bt_event_t& m = impl_->bt;
  m.utime = now_us;
  m.uid = static_cast<std::int16_t>(uid);
  m.node_type = type;
  m.node_name = name;
  m.path = path;
  m.from_status = static_cast<std::int8_t>(from);
  m.to_status = static_cast<std::int8_t>(to);
  impl_->write(kBtChannel, now_us, m);
}

std::size_t RunLcmLog::messages() const {
  return impl_->messages;
}

}  // namespace hero::explore
