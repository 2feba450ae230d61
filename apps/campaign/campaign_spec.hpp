#pragma once
// A `hero campaign` file: which explore missions (each with its world) are flown, by which stacks
// (subsets of the mission's odometry streams: HeRO with all of them, single-stream baselines), on
// which seeds, under which fault distributions. Format and semantics: docs/hero_campaign.md.
// Parsing is strict like every YAML reader of the project: unknown keys and bad values are
// CampaignError naming file:line: key.
#include <Eigen/Core>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace hero::campaign {

// A campaign (or a run folder) that cannot be read; the message says where and what.
class CampaignError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A value drawn uniformly in [lo, hi]; a single number in the file gives lo == hi (fixed).
struct Range {
  double lo = 0.0;
  double hi = 0.0;
};

enum class FaultKind { DustCloud, Darkness, Featureless, SensorDropout, StreamCrash, ImuOutage };
// Names in campaign files and reports: dust_cloud, darkness, featureless, sensor_dropout,
// stream_crash, imu_outage.
const char* faultKindName(FaultKind kind);
// Dust clouds, darkness and featureless zones have a place; the others act on a sensor or stream.
bool isRegional(FaultKind kind);

// Where a regional fault is centred (world frame of the mission's mine) and how big it is.
struct Where {
  enum class Type { MineWide, Box, Drifts };
  Type type = Type::MineWide;
  // Box: the centre is drawn uniformly in [box_min, box_max].
  Eigen::Vector3d box_min = Eigen::Vector3d::Zero(), box_max = Eigen::Vector3d::Zero();
  // Drifts: the centre is drawn uniformly by length along the floor-centre polylines of these
  // segments of the world (all of them when empty), between along_m.lo and along_m.hi metres from
  // each segment's first point, height_m above the floor centre line.
  std::vector<std::string> segments;
  Range along_m{0.0, 1e9};
  double height_m = 1.5;
  // The region is a sphere of this radius around the centre, fading over edge_m (Box, Drifts).
  Range radius_m{5.0, 5.0};
  Range edge_m{0.0, 0.0};
};

// One fault distribution: with `probability` per seed, one fault of `kind` is drawn from it.
struct FaultDistribution {
  FaultKind kind = FaultKind::DustCloud;
  int line = 0;  // in the campaign file, for messages
  double probability = 0.0;
  Where where;  // regional kinds only
  Range start_s{0.0, 0.0};
  // Darkness, featureless, dropouts, crashes, IMU outages: how long it lasts; dust: how long the
  // cloud holds its peak (between its rise and its settling).
  Range duration_s{10.0, 10.0};
  Range rise_s{1.0, 1.0}, settle_s{5.0, 5.0}, peak_density{0.8, 0.8};  // dust
  Range light_scale{0.0, 0.0};                                         // darkness
  Range texture_scale{0.1, 0.1};                                       // featureless
  Range rate_factor{0.0, 0.0};                                         // sensor dropouts
  std::vector<std::string> sensors;  // sensor dropouts: one drawn uniformly
  std::vector<std::string> streams;  // stream crashes: one drawn uniformly
  std::vector<std::string> imus;     // IMU outages: the IMUs stopped together (empty: every IMU)
};

// A stack: the streams of the base mission it keeps (supervised and emulated alike).
struct Stack {
  std::string name;
  std::vector<std::string> streams;
  int line = 0;
};

struct CampaignSpec {
  std::string name;
  std::string source;  // the campaign file, absolute
  std::uint64_t seed = 1;
  std::vector<std::string> missions;  // base explore missions, absolute paths
  std::uint64_t first_seed = 1;
  std::uint32_t seed_count = 1;
  std::vector<Stack> stacks;
  std::vector<FaultDistribution> faults;
};

// `file` labels messages; relative mission paths resolve against its directory. Throws
// CampaignError naming file:line: key.
CampaignSpec parseCampaign(const std::string& yaml_text, const std::string& file);
CampaignSpec loadCampaign(const std::string& path);

}  // namespace hero::campaign
