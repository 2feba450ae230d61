#include "executive/domain/scripted_services.hpp"

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>

#include "executive/bt/tick_error.hpp"
#include "executive/domain/hero_entries.hpp"

namespace hero::bt::domain {

namespace {

using mobility::CommandId;
using mobility::CommandStatus;

enum class Command : std::uint8_t {
  Takeoff = 0,
  Explore,
  NavigateTo,
  ReturnHome,
  WallFollow,
  Hover,
  AltitudeHold,
  AttitudeLand,
  OpenLoopLand,
  Count
};
constexpr std::size_t kCommandCount = static_cast<std::size_t>(Command::Count);

constexpr std::array<std::string_view, kCommandCount> kCommandNames{
    "takeoff", "explore",       "navigate_to",   "return_home",   "wall_follow",
    "hover",   "altitude_hold", "attitude_land", "open_loop_land"};
constexpr std::array<std::string_view, kCommandCount> kResultKeys{
    "svc_takeoff", "svc_explore",       "svc_navigate_to",   "svc_return_home",   "svc_wall_follow",
    "svc_hover",   "svc_altitude_hold", "svc_attitude_land", "svc_open_loop_land"};

enum class Svc : std::uint8_t { Global = 0, Local, Lander, Count };
constexpr std::size_t kSvcCount = static_cast<std::size_t>(Svc::Count);
constexpr std::array<std::string_view, kSvcCount> kCommandKeys{
    "svc_global_command", "svc_local_command", "svc_lander_command"};

constexpr std::string_view kLandedKey = "svc_landed";
constexpr std::string_view kExplorationDoneKey = "svc_exploration_done";
constexpr std::string_view kFailedStreamsKey = "svc_failed_streams";
constexpr std::string_view kReinitRequestsKey = "svc_reinit_requests";
constexpr std::string_view kReinitStreamsKey = "svc_reinit_streams";

}  // namespace

// The whole double: the entries it reads and writes, the current command of each service, and
// the four interface objects over them.
struct ScriptedServices::State {
  struct Current {
    CommandId id = 0;  // 0: idle
    Command command = Command::Takeoff;
  };

  std::array<Entry*, kCommandCount> results{};
  std::array<Entry*, kSvcCount> commands{};
  Entry* landed = nullptr;
  Entry* exploration_done = nullptr;
  Entry* failed_streams = nullptr;
  Entry* reinit_requests = nullptr;
  Entry* reinit_streams = nullptr;
  std::array<Current, kSvcCount> current{};
  std::array<CommandId, kSvcCount> issued{};

  void requireBound() const {
    if (landed == nullptr) {
      throw std::logic_error("ScriptedServices: used before bind() to a tree's blackboard");
    }
  }

  bool flag(const Entry* e) const {
    requireBound();
    return e->has_value && e->value.b;
  }

  CommandId start(Svc s, Command c) {
    requireBound();
    const auto i = static_cast<std::size_t>(s);
    current[i] = {++issued[i], c};
    assign(*commands[i], Value::ofString(std::string(kCommandNames[static_cast<std::size_t>(c)])));
    return current[i].id;
  }

  void stop(Svc s, CommandId id) {
    requireBound();
    const auto i = static_cast<std::size_t>(s);
    if (id == 0 || current[i].id != id) return;
    current[i].id = 0;
    assign(*commands[i], Value::ofString(""));
  }

  CommandStatus status(Svc s, CommandId id) const {
    requireBound();
    const Current& c = current[static_cast<std::size_t>(s)];
    if (id == 0 || c.id != id) return CommandStatus::Idle;
    const Entry& r = *results[static_cast<std::size_t>(c.command)];
    const std::string_view text = r.has_value ? std::string_view(r.value.s) : "running";
    if (text == "success") return CommandStatus::Succeeded;
    if (text == "failure") return CommandStatus::Failed;
    if (text != "running") {
      throw TickError("scripted services: '" + r.key + "' = '" + std::string(text) +
                      "' must be running, success or failure");
    }
    const bool landing = c.command == Command::AttitudeLand || c.command == Command::OpenLoopLand;
    return landing && flag(landed) ? CommandStatus::Succeeded : CommandStatus::Running;
  }

  int requestReinit(const mobility::ReinitSelection& selection) {
    requireBound();
    const auto count = [](const Entry& e) { return e.has_value ? e.value.i : std::int64_t{0}; };
    const std::int64_t asked = static_cast<std::int64_t>(selection.names.size()) +
                               (selection.failed ? count(*failed_streams) : 0);
    assign(*reinit_requests, Value::ofInt(count(*reinit_requests) + 1));
    assign(*reinit_streams, Value::ofInt(count(*reinit_streams) + asked));
    return static_cast<int>(asked);
  }

  class Global final : public mobility::GlobalNavigator {
   public:
    explicit Global(State& s) : s_(s) {}
    CommandId explore() override { return s_.start(Svc::Global, Command::Explore); }
    CommandId navigateTo(const Eigen::Vector3d&) override {
      return s_.start(Svc::Global, Command::NavigateTo);
    }
    CommandId returnHome() override { return s_.start(Svc::Global, Command::ReturnHome); }
    CommandStatus status(CommandId id) const override { return s_.status(Svc::Global, id); }
    void stop(CommandId id) override { s_.stop(Svc::Global, id); }
    bool explorationDone() const override { return s_.flag(s_.exploration_done); }

   private:
    State& s_;
  };

  class Local final : public mobility::LocalBehavior {
   public:
    explicit Local(State& s) : s_(s) {}
    CommandId wallFollow(double, mobility::WallSide) override {
      return s_.start(Svc::Local, Command::WallFollow);
    }
    CommandId hover() override { return s_.start(Svc::Local, Command::Hover); }
    CommandId altitudeHold(double) override { return s_.start(Svc::Local, Command::AltitudeHold); }
    CommandStatus status(CommandId id) const override { return s_.status(Svc::Local, id); }
    void stop(CommandId id) override { s_.stop(Svc::Local, id); }

   private:
    State& s_;
  };

  class Landing final : public mobility::Lander {
   public:
    explicit Landing(State& s) : s_(s) {}
    CommandId takeoff(double) override { return s_.start(Svc::Lander, Command::Takeoff); }
    CommandId attitudeLand() override { return s_.start(Svc::Lander, Command::AttitudeLand); }
    CommandId openLoopLand() override { return s_.start(Svc::Lander, Command::OpenLoopLand); }
    CommandStatus status(CommandId id) const override { return s_.status(Svc::Lander, id); }
    void stop(CommandId id) override { s_.stop(Svc::Lander, id); }
    bool landed() const override { return s_.flag(s_.landed); }

   private:
    State& s_;
  };

  class Reinit final : public mobility::ReinitRequester {
   public:
    explicit Reinit(State& s) : s_(s) {}
    int requestReinit(const mobility::ReinitSelection& selection) override {
      return s_.requestReinit(selection);
    }

   private:
    State& s_;
  };

  Global global{*this};
  Local local{*this};
  Landing lander{*this};
  Reinit reinit{*this};
};

ScriptedServices::ScriptedServices() : state_(std::make_unique<State>()) {}
ScriptedServices::~ScriptedServices() = default;

void ScriptedServices::declareEntries(LoadOptions& options) {
  for (std::string_view key : kResultKeys)
    declareRootEntry(options, key, ValueType::String, "the scripted services");
  for (std::string_view key : kCommandKeys)
    declareRootEntry(options, key, ValueType::String, "the scripted services");
  declareRootEntry(options, kLandedKey, ValueType::Bool, "the scripted services");
  declareRootEntry(options, kExplorationDoneKey, ValueType::Bool, "the scripted services");
  declareRootEntry(options, kFailedStreamsKey, ValueType::Int, "the scripted services");
  declareRootEntry(options, kReinitRequestsKey, ValueType::Int, "the scripted services");
  declareRootEntry(options, kReinitStreamsKey, ValueType::Int, "the scripted services");
}

void ScriptedServices::bind(Blackboard& bb) {
  State& s = *state_;
  for (std::size_t i = 0; i < kCommandCount; ++i) {
    s.results[i] = heroEntry(bb, kResultKeys[i], ValueType::String);
  }
  for (std::size_t i = 0; i < kSvcCount; ++i) {
    s.commands[i] = heroEntry(bb, kCommandKeys[i], ValueType::String);
    assign(*s.commands[i], Value::ofString(""));
  }
  s.landed = heroEntry(bb, kLandedKey, ValueType::Bool);
  s.exploration_done = heroEntry(bb, kExplorationDoneKey, ValueType::Bool);
  s.failed_streams = heroEntry(bb, kFailedStreamsKey, ValueType::Int);
  s.reinit_requests = heroEntry(bb, kReinitRequestsKey, ValueType::Int);
  s.reinit_streams = heroEntry(bb, kReinitStreamsKey, ValueType::Int);
  assign(*s.reinit_requests, Value::ofInt(0));
  assign(*s.reinit_streams, Value::ofInt(0));
  s.current = {};
}

ServiceSet ScriptedServices::services() {
  return {&state_->global, &state_->local, &state_->lander, &state_->reinit};
}

}  // namespace hero::bt::domain
