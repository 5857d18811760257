#include "flight/app/cycle_report.hpp"

#include "flight/math/fmath.hpp"
#include "interfaces/codec/codec.hpp"
#include "interfaces/codec/messages.hpp"

namespace rp::flight {

namespace {

const char* kind_name(Maneuver::Kind k) {
  switch (k) {
    case Maneuver::Kind::kTurn:
      return "turn";
    case Maneuver::Kind::kArc:
      return "arc";
    case Maneuver::Kind::kNone:
      break;
  }
  return "none";
}

// %.17g round-trips a double; JSON has no inf, so non-finite values print as null.
void num(std::FILE* out, double v) {
  if (v != v || v - v != 0.0)
    std::fputs("null", out);
  else
    std::fprintf(out, "%.17g", v);
}

void write_selected(std::FILE* out, const Planner& planner, const CycleResult& r) {
  const PathTree& tree = planner.tree();
  const Maneuver& m = r.maneuver;
  std::fprintf(out, "  \"selected\": {\"kind\": \"%s\", \"turn_deg\": ", kind_name(m.kind));
  num(out, fm::rad2deg(m.turn_rad));
  std::fputs(", \"curvature_1pm\": ", out);
  num(out, m.curvature);
  std::fputs(", \"length_m\": ", out);
  num(out, m.length_m);
  if (r.selected_rank >= 0) {
    std::fprintf(out, ", \"rank\": %d, \"rank_cost_s\": ", r.selected_rank);
    num(out, r.rank_cost);
    std::fputs(", \"ace_cost_s\": ", out);
    num(out, r.ace_cost);
    std::fputs(", \"path\": {\"turn_deg\": ", out);
    num(out, tree.params().turns_deg[r.path.turn]);
    std::fputs(", \"arcs_deg\": [", out);
    for (int level = 0; level < tree.depth(); ++level) {
      if (level) std::fputs(", ", out);
      num(out, tree.params().arcs_deg[r.path.arc[level]]);
    }
    std::fputs("]}", out);
  }
  std::fputs("},\n", out);
}

}  // namespace

void write_cycle_json(std::FILE* out, const Planner& planner, const CycleInput& in,
                      const CycleResult& r, const ReportOptions& opt) {
  const CycleStats& s = r.stats;
  std::fprintf(out, "{\n  \"outcome\": \"%s\",\n", to_string(r.outcome));
  std::fprintf(out, "  \"feasible\": %s,\n",
               r.outcome == CycleOutcome::kPathFound ? "true" : "false");
  std::fputs("  \"pose\": {\"x_m\": ", out);
  num(out, in.pose.x);
  std::fputs(", \"y_m\": ", out);
  num(out, in.pose.y);
  std::fputs(", \"heading_deg\": ", out);
  num(out, fm::rad2deg(in.pose.heading));
  std::fputs("},\n  \"goal\": {\"x_m\": ", out);
  num(out, in.goal.x);
  std::fputs(", \"y_m\": ", out);
  num(out, in.goal.y);
  std::fputs("},\n", out);
  write_selected(out, planner, r);
  std::fprintf(out, "  \"paths_ranked\": %d,\n  \"paths_lethal_costmap\": %d,\n",
               s.ranking.paths_ranked, s.ranking.paths_lethal);
  std::fprintf(out, "  \"paths_evaluated\": %d,\n  \"paths_feasible\": %d,\n", s.paths_evaluated,
               s.paths_feasible);
  std::fprintf(out, "  \"ace_evaluations\": %d,\n  \"ace_verdicts\": {", s.ace_evaluations);
  for (int v = 0; v < kVerdictCount; ++v)
    std::fprintf(out, "%s\"%s\": %d", v ? ", " : "", to_string(static_cast<AceVerdict>(v)),
                 s.verdicts[v]);
  std::fputs("},\n", out);
  std::fprintf(
      out,
      "  \"counts\": {\"points_in\": %d, \"points_used\": %d, \"heightmap_cells_updated\": %d, ",
      s.map.points_in, s.map.points_used, s.map.cells_updated);
  std::fprintf(
      out,
      "\"costmap_cells_analysed\": %d, \"costmap_cells_known\": %d, \"costmap_cells_lethal\": %d, ",
      s.costmap.cells_analysed, s.costmap.cells_known, s.costmap.cells_lethal);
  std::fprintf(out, "\"dijkstra_expanded\": %d},\n", s.dijkstra_expanded);
  std::fprintf(
      out, "  \"heuristic\": \"%s\",\n  \"tree\": {\"turns\": %d, \"arcs\": %d, \"depth\": %d},\n",
      planner.params().learned.enabled    ? "learned"
      : planner.params().gradient.enabled ? "gradient"
                                          : "none",
      planner.tree().turns(), planner.tree().arcs(), planner.tree().depth());
  std::fprintf(out, "  \"min_evaluations\": %d,\n  \"first_feasible\": %s,\n",
               planner.params().search.min_evaluations,
               planner.params().search.first_feasible ? "true" : "false");
  if (planner.params().learned.enabled && planner.learned().loaded()) {
    // The logits' bits, big-endian: equal CRCs on both targets mean bit-identical inference.
    const LearnedLayer& l = planner.learned();
    codec::Writer w;
    const int n = l.grid() * l.grid() * kLearnedHeadings;
    for (int i = 0; i < n; ++i) w.f32(l.logits()[i]);
    std::fprintf(out, "  \"learned\": {\"logits_crc32\": \"%08x\", \"multiply_adds\": %lld},\n",
                 static_cast<unsigned>(msg::crc32(w.bytes().data(), w.bytes().size())),
                 l.multiply_adds());
  }
  std::fprintf(out, "  \"clock\": \"%s\"", opt.clock);
  if (opt.phase_times) {
    std::fputs(",\n  \"phase_seconds\": {", out);
    double total = 0;
    for (int p = 0; p < kPhaseCount; ++p) {
      std::fprintf(out, "%s\"%s\": ", p ? ", " : "", phase_name(p));
      num(out, s.phase_s[p]);
      total += s.phase_s[p];
    }
    std::fputs(", \"total\": ", out);
    num(out, total);
    std::fputs("}", out);
  }
  std::fputs("\n}\n", out);
}

}  // namespace rp::flight
