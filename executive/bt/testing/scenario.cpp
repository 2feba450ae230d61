#include "executive/bt/testing/scenario.hpp"

#include "executive/bt/tick_error.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <utility>

namespace hero::bt::testing {
namespace {

int lineOf(const YAML::Node& n) {
  return n.Mark().line + 1;
}

struct NamedValue {
  std::string key;
  YAML::Node value;
  int line = 0;
};

struct StatusExpectation {
  std::string node;
  NodeStatus status = NodeStatus::Idle;
};

struct Expectation {
  std::vector<StatusExpectation> status;
  std::optional<std::vector<std::string>> running;
  std::optional<std::vector<std::string>> running_only;
  std::optional<NodeStatus> root;
  std::vector<NamedValue> blackboard;
};

struct Step {
  enum class Kind { Set, Advance, Tick, Expect, Fake } kind = Kind::Tick;
  int line = 0;
  std::vector<NamedValue> values;  // set
  std::int64_t advance_ms = 0;
  int ticks = 1;
  Expectation expect;
  std::vector<std::pair<std::string, FakeBehaviour>> fakes;
};

struct Scenario {
  std::string name;
  std::vector<Step> steps;
};

struct ScenarioFile {
  std::string path;
  std::string tree;
  bool fake_unknown_actions = true;
  std::map<std::string, ValueType> entries;
  std::map<std::string, FakeBehaviour> fakes;
  int fakes_line = 0;
  std::vector<Scenario> scenarios;
};

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& message) const {
    throw ScenarioError(file_, lineOf(at), message);
  }

  void expectMap(const YAML::Node& n, const std::string& what) const {
    if (!n.IsMap()) fail(n, what + " must be a mapping");
  }
  std::string scalar(const YAML::Node& n, const std::string& what) const {
    if (!n.IsScalar()) fail(n, what + " must be a single value");
    return n.Scalar();
  }
  std::int64_t integer(const YAML::Node& n, const std::string& what, std::int64_t min) const {
    std::int64_t v = 0;
    if (!n.IsScalar() || !YAML::convert<std::int64_t>::decode(n, v) || v < min) {
      fail(n, what + " must be an integer ≥ " + std::to_string(min) + ", not '" +
                  (n.IsScalar() ? n.Scalar() : "…") + "'");
    }
    return v;
  }
  NodeStatus status(const YAML::Node& n, const std::string& what) const {
    const std::string text = scalar(n, what);
    const auto s = statusNamed(text);
    if (!s) fail(n, what + " '" + text + "' is not IDLE, RUNNING, SUCCESS, FAILURE or SKIPPED");
    return *s;
  }
  std::vector<std::string> names(const YAML::Node& n, const std::string& what) const {
    if (!n.IsSequence()) fail(n, what + " must be a list of node names or paths");
    std::vector<std::string> out;
    for (const YAML::Node& e : n) out.push_back(scalar(e, "an entry of " + what));
    return out;
  }
  std::vector<NamedValue> values(const YAML::Node& n, const std::string& what) const {
    expectMap(n, what);
    std::vector<NamedValue> out;
    for (const auto& kv : n) {
      if (!kv.second.IsScalar())
        fail(kv.second, what + " '" + kv.first.Scalar() + "' must be a single value");
      out.push_back({scalar(kv.first, "a key of " + what), kv.second, lineOf(kv.first)});
    }
    return out;
  }
  FakeBehaviour behaviour(const YAML::Node& n) const {
    std::string text;
    if (n.IsScalar()) {
      text = n.Scalar();
    } else if (n.IsMap() && n.size() == 1) {
      const auto kv = *n.begin();
      text = scalar(kv.first, "a fake behaviour") + " " +
             scalar(kv.second, "a fake behaviour's tick count");
    } else {
      fail(n, "a fake behaviour is running, success, failure, succeed_after N or fail_after N");
    }
    const auto b = parseFakeBehaviour(text);
    if (!b)
      fail(n, "fake behaviour '" + text +
                  "' is not running, success, failure, succeed_after N or fail_after N");
    return *b;
  }
  std::vector<std::pair<std::string, FakeBehaviour>> fakes(const YAML::Node& n) const {
    expectMap(n, "fakes");
    std::vector<std::pair<std::string, FakeBehaviour>> out;
    for (const auto& kv : n)
      out.emplace_back(scalar(kv.first, "a fake's node id, name or path"), behaviour(kv.second));
    return out;
  }

  Expectation expectation(const YAML::Node& n) const {
    expectMap(n, "expect");
    Expectation e;
    for (const auto& kv : n) {
      const std::string key = scalar(kv.first, "a key of expect");
      if (key == "status") {
        expectMap(kv.second, "expect.status");
        for (const auto& s : kv.second) {
          const std::string node = scalar(s.first, "a node name or path");
          e.status.push_back({node, status(s.second, "the status of '" + node + "'")});
        }
      } else if (key == "running") {
        e.running = names(kv.second, "expect.running");
      } else if (key == "running_only") {
        e.running_only = names(kv.second, "expect.running_only");
      } else if (key == "root") {
        e.root = status(kv.second, "expect.root");
      } else if (key == "blackboard") {
        e.blackboard = values(kv.second, "expect.blackboard");
      } else {
        fail(kv.first,
             "unknown expectation '" + key + "' (status, running, running_only, root, blackboard)");
      }
    }
    return e;
  }

  Step step(const YAML::Node& n) const {
    if (n.IsScalar() && n.Scalar() == "tick") {
      Step s;
      s.line = lineOf(n);
      return s;
    }
    if (!n.IsMap() || n.size() != 1) {
      fail(n, "a step is one of set:, advance_ms:, tick:, expect:, fake: (one per list entry)");
    }
    const auto kv = *n.begin();
    const std::string key = scalar(kv.first, "a step");
    Step s;
    s.line = lineOf(kv.first);
    if (key == "set") {
      s.kind = Step::Kind::Set;
      s.values = values(kv.second, "set");
    } else if (key == "advance_ms") {
      s.kind = Step::Kind::Advance;
      s.advance_ms = integer(kv.second, "advance_ms", 0);
    } else if (key == "tick") {
      s.kind = Step::Kind::Tick;
      s.ticks = kv.second.IsNull() ? 1 : static_cast<int>(integer(kv.second, "tick", 1));
    } else if (key == "expect") {
      s.kind = Step::Kind::Expect;
      s.expect = expectation(kv.second);
    } else if (key == "fake") {
      s.kind = Step::Kind::Fake;
      s.fakes = fakes(kv.second);
    } else {
      fail(kv.first, "unknown step '" + key + "' (set, advance_ms, tick, expect, fake)");
    }
    return s;
  }

  ScenarioFile file(const YAML::Node& root) const {
    ScenarioFile f;
    f.path = file_;
    if (!root.IsMap()) fail(root, "a scenario file is a mapping with tree:, fakes: and scenarios:");
    bool has_scenarios = false;
    for (const auto& kv : root) {
      const std::string key = scalar(kv.first, "a top-level key");
      if (key == "tree") {
        f.tree = scalar(kv.second, "tree");
      } else if (key == "fake_unknown_actions") {
        if (!kv.second.IsScalar() ||
            !YAML::convert<bool>::decode(kv.second, f.fake_unknown_actions)) {
          fail(kv.second, "fake_unknown_actions must be true or false");
        }
      } else if (key == "entries") {
        expectMap(kv.second, "entries");
        for (const auto& e : kv.second) {
          const std::string type = scalar(e.second, "an entry type");
          const auto t =
              type == "string" ? std::optional(ValueType::String) : valueTypeFromName(type);
          if (!t) fail(e.second, "entry type '" + type + "' is not bool, int, double or string");
          f.entries[scalar(e.first, "an entry name")] = *t;
        }
      } else if (key == "fakes") {
        f.fakes_line = lineOf(kv.first);
        for (auto& [k, b] : fakes(kv.second)) f.fakes[k] = b;
      } else if (key == "scenarios") {
        has_scenarios = true;
        if (!kv.second.IsSequence()) fail(kv.second, "scenarios must be a list");
        for (const YAML::Node& sn : kv.second) {
          expectMap(sn, "a scenario");
          Scenario sc;
          bool has_steps = false;
          for (const auto& skv : sn) {
            const std::string skey = scalar(skv.first, "a key of a scenario");
            if (skey == "name") {
              sc.name = scalar(skv.second, "name");
            } else if (skey == "steps") {
              has_steps = true;
              if (!skv.second.IsSequence()) fail(skv.second, "steps must be a list");
              for (const YAML::Node& st : skv.second) sc.steps.push_back(step(st));
            } else {
              fail(skv.first, "unknown scenario key '" + skey + "' (name, steps)");
            }
          }
          if (sc.name.empty()) fail(sn, "a scenario needs a name:");
          if (!has_steps) fail(sn, "scenario '" + sc.name + "' has no steps:");
          f.scenarios.push_back(std::move(sc));
        }
      } else {
        fail(kv.first,
             "unknown key '" + key + "' (tree, entries, fake_unknown_actions, fakes, scenarios)");
      }
    }
    if (!has_scenarios) fail(root, "no scenarios: list");
    return f;
  }

 private:
  std::string file_;
};

bool plainScalar(const YAML::Node& n) {
  return n.Tag() != "!";
}

// The value a YAML scalar stands for, typed like `existing` when the tree has that entry.
std::optional<Value> valueFor(const YAML::Node& n, const Entry* existing,
                              const script::EnumRegistry* enums) {
  const std::string& text = n.Scalar();
  const std::optional<ValueType> type =
      existing != nullptr ? std::optional(existing->type) : std::nullopt;
  if (type == ValueType::String || (!type && !plainScalar(n))) return Value::ofString(text);
  bool b = false;
  std::int64_t i = 0;
  double d = 0.0;
  if ((!type || type == ValueType::Bool) && (text == "true" || text == "false"))
    return Value::ofBool(text == "true");
  if ((!type || type == ValueType::Int || type == ValueType::Double) &&
      YAML::convert<std::int64_t>::decode(n, i)) {
    return Value::ofInt(i);
  }
  if ((!type || type == ValueType::Double) && YAML::convert<double>::decode(n, d))
    return Value::ofDouble(d);
  if (type == ValueType::Int && enums != nullptr) {
    if (const auto e = enums->lookup(text)) return Value::ofInt(*e);
  }
  if (type == ValueType::Bool && YAML::convert<bool>::decode(n, b)) return Value::ofBool(b);
  if (!type) return Value::ofString(text);
  return std::nullopt;
}

class Runner {
 public:
  Runner(const ScenarioFile& file, TesterOptions options)
      : file_(file), options_(std::move(options)) {}

  ScenarioResult run(const std::string& tree_path, const Scenario& sc) {
    TreeTester t = load(tree_path);
    ScenarioResult r{sc.name, true, {}};
    for (const Step& s : sc.steps) {
      if (auto failure = step(t, s)) {
        r.passed = false;
        r.failure = *failure;
        break;
      }
    }
    return r;
  }

 private:
  std::string at(int line) const { return file_.path + ":" + std::to_string(line) + ": "; }

  TreeTester load(const std::string& tree_path) {
    try {
      return TreeTester::fromFile(tree_path, options_);
    } catch (const std::invalid_argument& e) {
      throw ScenarioError(file_.path, file_.fakes_line, e.what());
    }
  }

  std::optional<std::string> step(TreeTester& t, const Step& s) {
    switch (s.kind) {
      case Step::Kind::Set:
        for (const NamedValue& nv : s.values) {
          const auto v = valueFor(nv.value, t.entry(nv.key), options_.load.enums);
          if (!v) {
            return at(nv.line) + "'" + nv.value.Scalar() + "' is not a " +
                   toString(t.entry(nv.key)->type) + " (blackboard '" + nv.key + "')";
          }
          try {
            t.setValue(nv.key, *v);
          } catch (const std::invalid_argument& e) {
            return at(nv.line) + e.what();
          }
        }
        return std::nullopt;
      case Step::Kind::Advance:
        t.advance(s.advance_ms);
        return std::nullopt;
      case Step::Kind::Tick:
        try {
          t.tick(s.ticks);
        } catch (const TickError& e) {  // data written while the tree ran: this scenario fails
          return at(s.line) + "tick " + std::to_string(t.tickCount()) + ": " + e.what();
        }
        return std::nullopt;
      case Step::Kind::Fake:
        for (const auto& [key, b] : s.fakes) {
          if (t.setFake(key, b) == 0)
            return at(s.line) + "fake '" + key + "' names no fake action of the tree";
        }
        return std::nullopt;
      case Step::Kind::Expect:
        return expect(t, s);
    }
    return std::nullopt;
  }

  std::optional<std::string> expect(const TreeTester& t, const Step& s) {
    std::vector<std::string> failures;
    auto add = [&](std::optional<std::string> f) {
      if (f) failures.push_back(std::move(*f));
    };
    const Expectation& e = s.expect;
    for (const StatusExpectation& se : e.status) add(t.checkStatus(se.node, se.status));
    if (e.running) {
      for (const std::string& n : *e.running) add(t.checkStatus(n, NodeStatus::Running));
    }
    if (e.running_only) add(t.checkRunningOnly(*e.running_only));
    if (e.root) add(t.checkRoot(*e.root));
    for (const NamedValue& nv : e.blackboard) {
      const Entry* entry = t.entry(nv.key);
      const auto v = valueFor(nv.value, entry, options_.load.enums);
      if (!v) {
        add(at(nv.line) + "'" + nv.value.Scalar() + "' is not a " + toString(entry->type) +
            " (blackboard '" + nv.key + "')");
      } else {
        add(t.checkBlackboard(nv.key, *v));
      }
    }
    if (failures.empty()) return std::nullopt;
    std::string out = failures.front();
    for (std::size_t i = 1; i < failures.size(); ++i) out += "; " + failures[i];
    return out;
  }

  const ScenarioFile& file_;
  TesterOptions options_;
};

}  // namespace

ScenarioError::ScenarioError(const std::string& file, int line, const std::string& message)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " + message),
      file_(file),
      line_(line) {}

std::vector<ScenarioResult> runScenarioFile(const std::string& path,
                                            const ScenarioRunOptions& options) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ScenarioError(path, 0, "cannot read the scenario file");
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path, e.mark.line + 1, e.msg);
  }
  const ScenarioFile file = Reader(path).file(root);

  std::string tree_path;
  if (options.tree_override) {
    tree_path = *options.tree_override;
  } else if (file.tree.empty()) {
    throw ScenarioError(path, lineOf(root), "no tree: given (and no tree on the command line)");
  } else {
    tree_path = (std::filesystem::path(path).parent_path() / file.tree).string();
  }

  TesterOptions tester = options.tester;
  tester.fake_unknown_actions = file.fake_unknown_actions;
  for (const auto& [key, b] : file.fakes) tester.fakes[key] = b;
  for (const auto& [key, type] : file.entries) tester.load.root_entries[key] = type;
  Runner runner(file, std::move(tester));
  std::vector<ScenarioResult> results;
  for (const Scenario& sc : file.scenarios) results.push_back(runner.run(tree_path, sc));
  return results;
}

}  // namespace hero::bt::testing
