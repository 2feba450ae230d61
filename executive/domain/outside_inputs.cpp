#include "executive/domain/outside_inputs.hpp"

#include <array>

#include "executive/domain/hero_entries.hpp"

namespace hero::bt::domain {
namespace {

constexpr std::array<std::string_view, kOperatorCommandCount> kCommandNames{
    "OperatorNone", "OperatorAbort", "OperatorReturnHome", "OperatorResume"};

void mark(Entry& e, ValueType type) {
  e.value.type = type;
  e.has_value = true;
  ++e.sequence;
}

}  // namespace

std::string_view toString(OperatorCommand command) {
  const auto i = static_cast<std::size_t>(command);
  return i < kCommandNames.size() ? kCommandNames[i] : std::string_view("OperatorUnknown");
}

OutsideInputsWriter::OutsideInputsWriter(Blackboard& bb)
    : battery_(heroEntry(bb, kBatteryFractionKey, ValueType::Double)),
      armed_(heroEntry(bb, kVehicleArmedKey, ValueType::Bool)),
      command_(heroEntry(bb, kOperatorCommandKey, ValueType::Int)),
      command_us_(heroEntry(bb, kOperatorCommandUsKey, ValueType::Int)) {}

void OutsideInputsWriter::write(const OutsideInputs& inputs) {
  battery_->value.d = inputs.battery_fraction;
  mark(*battery_, ValueType::Double);
  armed_->value.b = inputs.vehicle_armed;
  mark(*armed_, ValueType::Bool);
  command_->value.i = static_cast<std::int64_t>(inputs.operator_command);
  mark(*command_, ValueType::Int);
  command_us_->value.i = inputs.operator_command_us;
  mark(*command_us_, ValueType::Int);
}

}  // namespace hero::bt::domain
