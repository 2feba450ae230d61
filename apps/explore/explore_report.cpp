#include "apps/explore/explore_report.hpp"

#include <cmath>
#include <cstdio>

#include "apps/explore/explore_plot.hpp"
#include "apps/fly/report_io.hpp"

namespace hero::explore {

using fly::jsonVector;
using nlohmann::json;

std::string summaryJson(const ExploreMission& mission, const ExploreResult& r) {
  json j;
  j["mission"] = mission.sim.name;
  j["source"] = mission.sim.source;
  j["world"] = mission.sim.world_path;
  j["tree"] = mission.tree_path;
  j["seed"] = mission.sim.seed;
  j["sim_time_s"] = r.sim_time_s;
  // Only a run stopped early has the key: what stopped it.
  if (r.stop_request != 0) j["interrupted"] = stopRequestName(r.stop_request);
  // Only a mission with a battery model has the key.
  if (std::isfinite(r.battery_fraction)) j["battery_fraction"] = r.battery_fraction;
  j["crashed"] = r.crashed;
  j["crash"] = fly::crashJson(r.crash);
  j["landed"] = r.landed;
  j["tree_status"] = r.tree_status;
  j["tree_error"] = r.tree_error.empty() ? json(nullptr) : json(r.tree_error);
  j["tree_end_s"] = r.tree_end_s ? json(*r.tree_end_s) : json(nullptr);
  j["ticks"] = r.ticks;
  j["takeoffs"] = r.takeoffs;
  json touchdowns = json::array();
  for (const sim::Touchdown& t : r.touchdowns) {
    touchdowns.push_back({{"t_s", static_cast<double>(t.stamp_us) * 1e-6},
                          {"p_world", jsonVector(t.p_world)},
                          {"vertical_speed_m_s", t.vertical_speed_m_s}});
  }
  j["touchdowns"] = touchdowns;
  j["recoveries"] = r.recoveries;
  j["tree_reinit_requests"] = r.tree_reinit_requests;
  j["action_seconds"] = r.action_seconds;
  json actions = json::array();
  for (const ActionSpan& a : r.actions) {
    actions.push_back({{"action", a.action},
                       {"name", a.name},
                       {"start_s", a.start_s},
                       {"end_s", a.end_s},
                       {"status", a.status}});
  }
  j["actions"] = actions;
  j["map"] = {{"free_voxels", r.map_free_voxels},
              {"occupied_voxels", r.map_occupied_voxels},
              {"free_m3", r.map_free_m3},
              {"free_true_fraction", r.map_free_true_fraction}};
  j["path_length_m"] = r.path_length_m;
  j["max_distance_from_start_m"] = r.max_distance_from_start_m;
  j["max_position_error_m"] = r.max_position_error_m;
  j["switches"] = r.switches;
  j["frame_breaks"] = r.frame_breaks;
  j["reinit_requests"] = r.reinit_requests;
  j["lcm_messages"] = r.lcm_messages;
  j["mobility"] = {{"scans_inserted", r.stack.scans_inserted},
                   {"scans_not_mapped", r.stack.scans_not_mapped},
                   {"plans", r.stack.plans},
                   {"replans", r.stack.replans},
                   {"rechecks", r.stack.rechecks},
                   {"decisions", r.stack.decisions},
                   {"unreachable_marked", r.stack.unreachable_marked},
                   {"map_restarts", r.stack.map_restarts},
                   {"last_reason", r.stack.last_reason}};
  return j.dump(2) + "\n";
}

void writeExploreReport(const ExploreMission& mission, const ExploreResult& r,
                        const std::string& out_dir) {
  const std::filesystem::path dir(out_dir);
  std::filesystem::create_directories(dir);
  fly::openForWriting(dir / "summary.json") << summaryJson(mission, r);

  std::ofstream csv = fly::openForWriting(dir / "state.csv");
  csv << "t_s,x_true,y_true,z_true,x_est,y_est,z_est,yaw_true,yaw_est,est_valid,q_p,q_gpz,q_vxy,"
         "q_vz,q_att,selected,best_service,action,dust,on_floor,control_mode\n";
  for (const ExploreRow& row : r.rows) {
    char line[384];
    std::snprintf(
        line, sizeof line,
        "%.3f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%d,%d,%d,%d,%d,%d,%s,%s,%s,%.3f,%d,%s\n",
        row.t_s, row.p_true.x(), row.p_true.y(), row.p_true.z(), row.p_est.x(), row.p_est.y(),
        row.p_est.z(), row.yaw_true_rad, row.yaw_est_rad, row.est_valid, row.quality.p,
        row.quality.gpz, row.quality.vxy, row.quality.vz, row.quality.att,
        row.selected >= 0 ? r.stream_names.at(static_cast<std::size_t>(row.selected)).c_str() : "",
        row.best_service.c_str(), row.action.c_str(), row.dust_density, row.on_floor,
        row.control_mode);
    csv << line;
  }
  std::ofstream events = fly::openForWriting(dir / "events.csv");
  events << "t_s,kind,subject,from,to,reason\n";
  for (const std::string& e : r.event_log) events << e << "\n";
  fly::openForWriting(dir / "report.svg") << reportSvg(mission, r);
}

}  // namespace hero::explore
