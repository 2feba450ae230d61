#include "apps/fly/fly_report.hpp"

#include <cstdio>

#include "apps/fly/report_io.hpp"

namespace hero::fly {

using nlohmann::json;

std::string summaryJson(const FlyMission& mission, const FlyResult& r) {
  json j;
  j["mission"] = mission.name;
  j["source"] = mission.source;
  j["world"] = mission.world_path;
  j["seed"] = mission.seed;
  j["sim_time_s"] = r.sim_time_s;
  // Only a flight stopped early has the key: what stopped it.
  if (r.stop_request != 0) j["interrupted"] = stopRequestName(r.stop_request);
  j["crashed"] = r.crashed;
  j["crash"] = crashJson(r.crash);
  j["landed"] = r.landed;
  j["touchdown_vertical_speed_m_s"] =
      r.last_touchdown ? json(r.last_touchdown->vertical_speed_m_s) : json(nullptr);
  j["max_position_error_m"] = r.max_position_error_m;
  j["switches"] = r.switches;
  j["reinit_requests"] = r.reinit_requests;
  j["events"] = r.events;
  json segments = json::array();
  bool all_completed = !r.segments.empty();
  for (const SegmentResult& s : r.segments) {
    segments.push_back(
        {{"label", s.label},
         {"type", toString(s.type)},
         {"start_s", s.start_s},
         {"end_s", s.end_s},
         {"completed", s.completed},
         {"tracked", s.tracked.empty() ? json(nullptr) : json(s.tracked)},
         {"rms_error", jsonNumber(s.rms_error)},
         {"max_error", jsonNumber(s.max_error)},
         {"mean_speed_m_s", s.mean_speed_m_s},
         {"local_status", s.local_status.empty() ? json(nullptr) : json(s.local_status)}});
    all_completed = all_completed && s.completed;
  }
  j["segments"] = segments;
  j["segments_flown"] = r.segments.size();
  j["segments_planned"] = mission.segments.size();
  j["all_segments_completed"] = all_completed && r.segments.size() == mission.segments.size();
  return j.dump(2) + "\n";
}

void writeFlyReport(const FlyMission& mission, const FlyResult& r, const std::string& out_dir) {
  const std::filesystem::path dir(out_dir);
  std::filesystem::create_directories(dir);
  openForWriting(dir / "summary.json") << summaryJson(mission, r);

  std::ofstream csv = openForWriting(dir / "state.csv");
  csv << "t_s,segment,x_true,y_true,z_true,x_est,y_est,z_est,vx_true,vy_true,vz_true,vx_est,"
         "vy_est,vz_est,yaw_true,yaw_est,height_true,height_est,est_valid,q_p,q_gpz,q_vxy,q_vz,"
         "q_att,selected,dust,on_floor,x_ref,y_ref,z_ref,control_mode,input_fault,local_status,"
         "offset_est,free_ahead_est,offset_true\n";
  for (const StateRow& row : r.rows) {
    char line[512];
    std::snprintf(
        line, sizeof line,
        "%.3f,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,"
        "%.4f,%.4f,%d,%d,%d,%d,%d,%d,%s,%.3f,%d,%.4f,%.4f,%.4f,%s,%s,%s,%.4f,%.4f,%.4f\n",
        row.t_s, row.segment, row.p_true.x(), row.p_true.y(), row.p_true.z(), row.p_est.x(),
        row.p_est.y(), row.p_est.z(), row.v_true.x(), row.v_true.y(), row.v_true.z(), row.v_est.x(),
        row.v_est.y(), row.v_est.z(), row.yaw_true_rad, row.yaw_est_rad, row.height_true_m,
        row.height_est_m, row.est_valid, row.quality.p, row.quality.gpz, row.quality.vxy,
        row.quality.vz, row.quality.att,
        row.selected >= 0 ? r.stream_names.at(static_cast<std::size_t>(row.selected)).c_str() : "",
        row.dust_density, row.on_floor, row.p_ref.x(), row.p_ref.y(), row.p_ref.z(),
        row.control_mode, row.input_fault, row.local_status, row.offset_est_m, row.free_ahead_est_m,
        row.offset_true_m);
    csv << line;
  }
  std::ofstream events = openForWriting(dir / "events.csv");
  events << "t_s,kind,stream,from,to,reason\n";
  for (const std::string& e : r.event_log) events << e << "\n";
}

}  // namespace hero::fly
