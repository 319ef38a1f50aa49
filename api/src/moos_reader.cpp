// MOOS-IvP .bhv reader: the legs of the first BHV_GoToDepth block, read as pHelmIvP's BHV_GoToDepth
// reads them (moos-ivp ivp/src/lib_behaviors-marine/BHV_GoToDepth.cpp, docs/missions.md section 2):
//   depth = d1,t1:d2,t2:...   pairs separated by ':', each a depth [m, positive down] and an optional
//                             hold time [s] at that depth after arriving (0 when absent); both >= 0;
//                             several `depth` lines append their pairs;
//   repeat = N                the sequence is flown N more times (N + 1 passes);
//   perpetual = true          the helm restarts the sequence each time it completes: one run is imported;
//   capture_delta = c         (or arrival_delta) arrival is declared within c m of the depth (default 1 m),
//                             or when the vehicle crosses it; the hold starts then.
// Other behaviours, process configurations and mode declarations are skipped, each with its reason.
#include <algorithm>
#include <cctype>
#include <cmath>

#include "heave/api/limits.hpp"
#include "heave/api/reader.hpp"
#include "heave/limits.hpp"
#include "mission_io.hpp"

namespace heave::api::missions {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

struct Param {
  std::string key;  // lower case
  std::string_view value;
  std::size_t line;
};

struct Block {
  enum class Kind { Behavior, Process, Mode } kind = Kind::Behavior;
  std::string name;  // BHV_GoToDepth, the process name, or the mode declaration
  std::size_t line = 0;
  std::size_t index = 0;
  bool opened = false;
  std::vector<Param> params;
  std::string param(std::string_view key) const {  // the last value given
    for (auto it = params.rbegin(); it != params.rend(); ++it) {
      if (it->key == key) return std::string(trim(it->value));
    }
    return "";
  }
};

// "key = value" -> (key, value), or nullopt without '='.
std::optional<std::pair<std::string_view, std::string_view>> assignment(std::string_view line) {
  const std::size_t eq = line.find('=');
  if (eq == std::string_view::npos) return std::nullopt;
  return std::pair{trim(line.substr(0, eq)), trim(line.substr(eq + 1))};
}

struct Parsed {
  std::vector<Block> blocks;
  std::vector<ItemNote> directives;  // nsplug lines
};

std::variant<Parsed, Problem> parse_blocks(const TextLines& text) {
  Parsed out;
  std::optional<Block> open;
  for (std::size_t i = 0; i < text.lines.size(); ++i) {
    const std::size_t ln = i + 1;
    std::string_view line = text.lines[i];
    if (const std::size_t c = line.find("//"); c != std::string_view::npos) line = line.substr(0, c);
    line = trim(line);
    if (line.empty()) continue;
    if (open) {
      if (line.front() == '}') {
        if (!open->opened)
          return invalid_mission(Place{open->index, ln, ""},
                                 "a '}' before the '{' of the block on line " + std::to_string(open->line),
                                 InputCode::Syntax);
        out.blocks.push_back(std::move(*open));
        open.reset();
        continue;
      }
      if (line.front() == '{') {
        if (open->opened)
          return invalid_mission(Place{open->index, ln, ""},
                                 "a second '{' inside the block opened on line " + std::to_string(open->line),
                                 InputCode::Syntax);
        open->opened = true;
        line = trim(line.substr(1));
        if (line.empty()) continue;
      }
      if (!open->opened) {
        return invalid_mission(
            Place{open->index, ln, ""},
            "expected '{' to open the block of line " + std::to_string(open->line) + ", got " + quote(line),
            InputCode::Syntax);
      }
      if (const auto kv = assignment(line)) open->params.push_back({lower(kv->first), kv->second, ln});
      continue;
    }
    const std::string low = lower(line);
    if (line.front() == '#') {
      out.directives.push_back({Place{0, ln, ""}, "nsplug directive " + quote(line),
                                "a preprocessor line: heave reads the file as it is, without nsplug's expansion"});
      continue;
    }
    const auto kv = assignment(line);
    const std::string key = kv ? lower(kv->first) : "";
    Block b;
    if (key == "behavior") {
      b.kind = Block::Kind::Behavior;
    } else if (key == "processconfig") {
      b.kind = Block::Kind::Process;
    } else if (low.starts_with("set ") && line.find('{') != std::string_view::npos) {
      b.kind = Block::Kind::Mode;  // set MODE = ACTIVE { condition = ... } ACTIVE_SUBMODE
    } else {
      continue;  // initialize, top-level .moos settings, ...
    }
    b.line = ln;
    b.index = out.blocks.size();
    if (b.index >= kMaxMissionItems) {
      return invalid_mission(Place{b.index, ln, ""},
                             "more than " + std::to_string(kMaxMissionItems) + " blocks, the limit of a mission file",
                             InputCode::TooManyItems);
    }
    std::string_view name = b.kind == Block::Kind::Mode ? line : kv->second;
    if (const std::size_t brace = name.find('{'); brace != std::string_view::npos) {
      b.opened = true;
      if (const std::size_t close = name.find('}', brace); close != std::string_view::npos) {
        b.name = std::string(trim(name.substr(0, brace)));
        out.blocks.push_back(std::move(b));  // a one-line block: "set MODE = X { c = 1 } Y"
        continue;
      }
      name = trim(name.substr(0, brace));
    }
    b.name = std::string(name);
    open = std::move(b);
  }
  if (open) {
    return invalid_mission(Place{open->index, open->line, ""},
                           "the block " + quote(open->name) + " opened here is not closed before the end of the file",
                           InputCode::Syntax);
  }
  return out;
}

// The value of a GoToDepth parameter, refused when it still holds an nsplug macro.
std::optional<Problem> macro_check(const Param& p) {
  if (p.value.find("$(") != std::string_view::npos || p.value.find("<$") != std::string_view::npos) {
    return invalid_mission(Place{0, p.line, ""},
                           p.key + " = " + quote(p.value) + " holds an nsplug macro: expand the file with nsplug first",
                           InputCode::Macro);
  }
  return std::nullopt;
}

std::string block_label(const Block& b) {
  switch (b.kind) {
    case Block::Kind::Behavior: {
      const std::string n = b.param("name");
      return b.name + (n.empty() ? "" : " " + n);
    }
    case Block::Kind::Process: return "ProcessConfig = " + b.name;
    default: return b.name;
  }
}

}  // namespace

ImportResult read_moos(std::string_view text) {
  auto lines = split_lines(text);
  if (auto* p = std::get_if<Problem>(&lines)) return *p;
  auto parsed = parse_blocks(std::get<TextLines>(lines));
  if (auto* p = std::get_if<Problem>(&parsed)) return *p;
  Parsed& blocks = std::get<Parsed>(parsed);

  ImportedMission m;
  m.format = "moos";
  m.datum = "the sea surface: BHV_GoToDepth depths are metres below the surface (NAV_DEPTH)";
  m.sign_convention = "positive down, as heave's depths: each depth is taken as it is";
  const Block* gtd = nullptr;
  for (const Block& b : blocks.blocks) {
    const Place at{b.index, b.line, ""};
    if (b.kind == Block::Kind::Behavior && lower(b.name) == "bhv_gotodepth") {
      if (gtd == nullptr) {
        gtd = &b;
        continue;
      }
      m.skipped.push_back({at, block_label(b),
                           "a second BHV_GoToDepth: the helm's conditions decide which runs when, so "
                           "heave imports only the first (line " +
                               std::to_string(gtd->line) + ")"});
    } else if (b.kind == Block::Kind::Behavior) {
      m.skipped.push_back({at, block_label(b), "not a BHV_GoToDepth: it sets no timed depth sequence"});
    } else if (b.kind == Block::Kind::Process) {
      m.skipped.push_back({at, block_label(b), "a MOOS process configuration (for the .moos file), not a behaviour"});
    } else {
      m.skipped.push_back({at, quote(b.name), "a helm mode declaration, not a behaviour"});
    }
  }
  for (ItemNote& d : blocks.directives) m.notes.push_back(std::move(d));
  if (gtd == nullptr) {
    std::vector<FieldError> errors{{"",
                                    "no BHV_GoToDepth block: the file has no depth sequence heave can read (" +
                                        std::to_string(blocks.blocks.size()) + " blocks)",
                                    InputCode::NoDepthChange}};
    for (const ItemNote& s : m.skipped) errors.push_back({s.at.field(), s.item + ": " + s.text, InputCode::Skipped});
    return invalid_mission(std::move(errors));
  }

  // The depth pairs, in order over every `depth` line; the scalar parameters, the last given.
  struct Pair {
    double depth, time;
    std::size_t line;
  };
  std::vector<Pair> pairs;
  long long repeat = 0;
  bool perpetual = false;
  double capture = 1.0;
  std::optional<double> duration;
  std::size_t depth_line = 0;
  for (const Param& p : gtd->params) {
    if (auto e = macro_check(p)) return *e;
    const Place at{gtd->index, p.line, ""};
    if (p.key == "depth") {
      depth_line = depth_line == 0 ? p.line : depth_line;
      std::string_view rest = p.value;
      std::size_t k = 0;
      while (true) {
        const std::size_t colon = rest.find(':');
        const std::string_view pair = trim(rest.substr(0, colon));
        ++k;
        const std::size_t comma = pair.find(',');
        const std::string_view d = trim(pair.substr(0, comma));
        const std::string_view t =
            comma == std::string_view::npos ? std::string_view("0") : trim(pair.substr(comma + 1));
        const auto dv = parse_number(d), tv = parse_number(t);
        if (pair.empty() || !dv || !tv || t.find(',') != std::string_view::npos) {
          return invalid_mission(at,
                                 "depth pair " + std::to_string(k) + " " + quote(pair) +
                                     " is not 'depth' or 'depth,time' with numbers (as BHV_GoToDepth reads it)",
                                 InputCode::Syntax);
        }
        if (*dv < 0 || *tv < 0) {
          return invalid_mission(at,
                                 "depth pair " + std::to_string(k) + " " + quote(pair) +
                                     ": BHV_GoToDepth refuses a negative depth or time",
                                 InputCode::Range);
        }
        if (*dv > kValidRange.depth || *tv > kValidRange.duration) {
          return invalid_mission(at,
                                 "depth pair " + std::to_string(k) + " " + quote(pair) + ": depths are at most " +
                                     format_number(kValidRange.depth) + " m and holds at most " +
                                     format_number(kValidRange.duration) + " s",
                                 InputCode::Range);
        }
        pairs.push_back({*dv, *tv, p.line});
        if (pairs.size() > static_cast<std::size_t>(kValidRange.max_legs)) {
          return invalid_mission(
              at, "more than " + std::to_string(kValidRange.max_legs) + " depth pairs, the limit of a schedule's legs",
              InputCode::TooManyLegs);
        }
        if (colon == std::string_view::npos) break;
        rest = rest.substr(colon + 1);
      }
    } else if (p.key == "repeat") {
      const auto v = parse_number(p.value);
      if (!v || *v < 0 || *v != std::floor(*v)) {
        return invalid_mission(at, "repeat = " + quote(p.value) + " must be a whole number >= 0", InputCode::Range);
      }
      if (*v > kValidRange.max_legs) {
        return invalid_mission(
            at,
            "repeat = " + quote(p.value) + " would give more than " + std::to_string(kValidRange.max_legs) + " legs",
            InputCode::TooManyLegs);
      }
      repeat = static_cast<long long>(*v);
    } else if (p.key == "perpetual") {
      const std::string v = lower(trim(p.value));
      if (v != "true" && v != "false")
        return invalid_mission(at, "perpetual = " + quote(p.value) + " must be true or false", InputCode::Choice);
      perpetual = v == "true";
    } else if (p.key == "capture_delta" || p.key == "arrival_delta") {
      const auto v = parse_number(p.value);
      if (!v || *v < 0)
        return invalid_mission(at, p.key + " = " + quote(p.value) + " must be a number of metres >= 0",
                               InputCode::Range);
      capture = *v;
    } else if (p.key == "duration") {
      if (const auto v = parse_number(p.value)) duration = *v;
    }
  }
  if (pairs.empty()) {
    return invalid_mission(Place{gtd->index, gtd->line, ""}, "the BHV_GoToDepth block has no depth = ... parameter",
                           InputCode::NoDepthChange);
  }
  const std::size_t passes = static_cast<std::size_t>(repeat) + 1;
  if (pairs.size() * passes > static_cast<std::size_t>(kValidRange.max_legs)) {
    return invalid_mission(Place{gtd->index, depth_line, ""},
                           std::to_string(pairs.size()) + " depth pairs flown " + std::to_string(passes) +
                               " times (repeat = " + std::to_string(repeat) + ") give more than " +
                               std::to_string(kValidRange.max_legs) + " legs",
                           InputCode::TooManyLegs);
  }
  for (std::size_t pass = 0; pass < passes; ++pass) {
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      ImportedLeg leg;
      leg.target_depth = pairs[k].depth;
      leg.dwell = pairs[k].time;
      leg.from = Place{k, pairs[k].line, ""};
      m.legs.push_back(leg);
    }
  }
  m.source.push_back({"behavior", gtd->param("name")});
  m.source.push_back({"line", static_cast<long long>(gtd->line)});
  m.source.push_back({"depth_pairs", static_cast<long long>(pairs.size())});
  m.source.push_back({"repeat", repeat});
  m.source.push_back({"passes", static_cast<long long>(passes)});
  m.source.push_back({"perpetual", perpetual});
  m.source.push_back({"capture_delta_m", capture});
  if (duration) m.source.push_back({"duration_s", *duration});
  const Place at{gtd->index, gtd->line, ""};
  if (perpetual) {
    m.notes.push_back({at, "perpetual = true",
                       "the helm restarts the depth sequence each time it completes, while the "
                       "behaviour's conditions hold: heave imports one run of it (" +
                           std::to_string(passes) + " passes)"});
  }
  m.notes.push_back({at, "capture_delta = " + format_number(capture),
                     "BHV_GoToDepth starts a hold when the vehicle is within " + format_number(capture) +
                         " m of the depth or crosses it; heave's legs arrive at the depth exactly, at rest"});
  if (duration) {
    m.notes.push_back(
        {at, "duration = " + format_number(*duration),
         "the helm ends the behaviour after " + format_number(*duration) + " s, whatever is left of its sequence"});
  }
  return m;
}

}  // namespace heave::api::missions
