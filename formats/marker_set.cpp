#include "marker_set.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <map>
#include <set>

namespace og::api {
namespace {

// landmark, right-side names, left-side names: Winter | gait2392 | Plug-in Gait (and common
// additions to it: RGT/LGT trochanters, RFIB/LFIB fibula heads, RSHO/LSHO shoulders or C7 for the
// trunk) | C-Motion's (RGRT, RLFC, RLMA, RCAL) | Qualisys CAST (R_FTC, R_FLE, R_FAL, R_FCC, R_FM5)
// and the same anatomical names without the underscore (the RRIS40 set: RFLE lateral epicondyle,
// RFAL lateral malleolus, RFCC calcaneus, RFMT5 5th metatarsal head) | the Human Body Model's
// (RGTRO greater trochanter, RLM lateral malleolus) | BTS' Davis protocol (SMART's labels: "r met"
// the 5th metatarsal head, "r knee 1" the lateral femoral epicondyle, "r mall" the lateral
// malleolus; ezc3d-testFiles' FP_Type1.c3d and BTS.c3d) | c3d.org sample_26's knee joint line
// ("r_knjntln") and sample_33's second toe (RToe2; its set not identified by name) | the
// lateral femoral condyle and malleolus as Griffith University's and OpenSim's walking trials
// label them (RFCL, RMALL: rtosim's ViconNexus walking_1, modenaxe's PS_ngait; RLMAL and the
// 1st/2nd metatarsal heads RMT2, RMT1 where no 5th is marked: opensim-core's walking2/5) |
// LASEM's (psbiomech: RLEPI lateral femoral epicondyle, RLMAL) | French labs' names, as their
// files' DESCRIPTIONS spell them out: MAC's (BTKData's Res16bits.c3d: RCL condyle latéral, RML
// malléole latérale) and Biogesta Saga-3RT's, side last (c3d.org sample_30's marche281: GTD grand
// trochanter droit, CDED condyle externe, TLND talon, MT5D; G gauche for the left) | c3d.org
// sample_10's TYPE-3 (RLKN "Right Lateral Knee"; its RANK is described medial, c3d_points.hpp)
// | sample_34's model points named in full, as Xsens MVN names its segments' points
// (pRightAcromion, pRightGreaterTrochanter, pRightKneeLatEpicondyle, pRightLatMalleolus,
// pRightHeelFoot, pRightFifthMetatarsal) | a Qualisys lab's lateral toe, RLA_TOE
// (tsalemink/C3D-parser's AUC trial, with RTROC trochanters and RFIB). Names match by marker_key:
// case, spaces and a subject prefix aside.
struct Row {
  Landmark landmark;
  std::vector<std::string> right, left;
};

const std::array<Row, kLandmarkCount>& table() {
  static const std::array<Row, kLandmarkCount> rows = {{
      {Landmark::kTrunkTop,
       {"rib", "r_rib", "R.Shoulder", "R.Acromium", "RSHO", "C7", "CV7", "R_SAJ", "pRightAcromion"},
       {"l_rib", "L.Shoulder", "L.Acromium", "LSHO", "L_SAJ", "pLeftAcromion"}},
      {Landmark::kHip,
       {"hip", "r_hip", "R.Trochanter", "R.GreaterTrochanter", "RGT", "RGRT", "R_FTC", "RGTRO",
        "GTD", "pRightGreaterTrochanter"},
       {"l_hip", "L.Trochanter", "L.GreaterTrochanter", "LGT", "LGRT", "L_FTC", "LGTRO", "GTG",
        "pLeftGreaterTrochanter"}},
      {Landmark::kKnee,
       {"knee", "r_knee", "R.Knee.Lat", "R.Knee", "RKNE", "RLFC", "R_FLE", "RFLE", "r_knjntln",
        "r knee 1", "RFCL", "RLEPI", "RCL", "CDED", "RLKN", "pRightKneeLatEpicondyle"},
       {"l_knee", "L.Knee.Lat", "L.Knee", "LKNE", "LLFC", "L_FLE", "LFLE", "l_knjntln", "l knee 1",
        "LFCL", "LLEPI", "LCL", "CDEG", "LLKN", "pLeftKneeLatEpicondyle"}},
      {Landmark::kShankTop,
       {"fibula", "r_fibula", "R.Fibula", "RFIB"},
       {"l_fibula", "L.Fibula", "LFIB"}},
      {Landmark::kAnkle,
       {"ankle", "r_ankle", "R.Ankle.Lat", "R.Ankle", "RANK", "RLMA", "R_FAL", "RFAL", "RLM",
        "r mall", "RMALL", "RLMAL", "RML", "pRightLatMalleolus"},
       {"l_ankle", "L.Ankle.Lat", "L.Ankle", "LANK", "LLMA", "L_FAL", "LFAL", "LLM", "l mall",
        "LMALL", "LLMAL", "LML", "pLeftLatMalleolus"}},
      {Landmark::kHeel,
       {"heel", "r_heel", "R.Heel", "RHEE", "RCAL", "R_FCC", "RFCC", "TLND", "pRightHeelFoot"},
       {"l_heel", "L.Heel", "LHEE", "LCAL", "L_FCC", "LFCC", "TLNG", "pLeftHeelFoot"}},
      {Landmark::kForefoot,
       {"mt5", "r_mt5", "toe", "r_toe", "R.Midfoot.Lat", "R.Toe.Tip", "R.Toe", "RMT5", "RTOE",
        "R.TO", "R_FM5", "RFMT5", "RToe2", "r met", "RMT2", "RMT1", "MT5D", "pRightFifthMetatarsal",
        "RLA_TOE"},
       {"l_mt5", "l_toe", "L.Midfoot.Lat", "L.Toe.Tip", "L.Toe", "LMT5", "LTOE", "L.TO", "L_FM5",
        "LFMT5", "LToe2", "l met", "LMT2", "LMT1", "MT5G", "pLeftFifthMetatarsal", "LLA_TOE"}},
  }};
  return rows;
}

}  // namespace

const char* landmark_name(Landmark l) {
  static const char* names[kLandmarkCount] = {"trunk_top", "hip",  "knee",    "shank_top",
                                              "ankle",     "heel", "forefoot"};
  return names[static_cast<int>(l)];
}

const std::vector<std::string>& marker_names(Landmark l, Side side) {
  const Row& row = table()[static_cast<int>(l)];
  return side == Side::kRight ? row.right : row.left;
}

bool landmark_optional(Landmark l, Side side) {
  return l == Landmark::kShankTop || (l == Landmark::kTrunkTop && side == Side::kLeft);
}

namespace {

// The label after a "Subject:" prefix, trimmed, in upper case.
std::string raw_key(const std::string& label) {
  const auto colon = label.rfind(':');
  std::string s = colon == std::string::npos ? label : label.substr(colon + 1);
  const auto space = [](unsigned char c) { return std::isspace(c) != 0; };
  s.erase(s.begin(), std::find_if_not(s.begin(), s.end(), space));
  s.erase(std::find_if_not(s.rbegin(), s.rend(), space).base(), s.end());
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// Without the separators labs put between side and name ("R ASIS", "R_ASIS", "R.ASIS": RASIS).
std::string squeezed(std::string s) {
  std::erase_if(s, [](char c) { return c == ' ' || c == '_' || c == '.' || c == '-'; });
  return s;
}

}  // namespace

std::string marker_key(const std::string& label) { return squeezed(raw_key(label)); }

namespace {

// The longest '_'-ended prefix of two or more characters that at least three quarters of the
// keys (four or more) carry with a name after it; empty when none.
std::string subject_prefix(const std::vector<std::string>& keys) {
  std::map<std::string, std::size_t> count;
  std::size_t named = 0;
  for (const std::string& k : keys) {
    if (k.empty()) continue;
    ++named;
    for (auto at = k.find('_', 2); at != std::string::npos && at + 1 < k.size();
         at = k.find('_', at + 1))
      ++count[k.substr(0, at + 1)];
  }
  std::string best;
  for (const auto& [prefix, n] : count)
    if (n >= 4 && 4 * n >= 3 * named && prefix.size() > best.size()) best = prefix;
  return best;
}

// Plug-in Gait's joint outputs, R or L and the joint before these.
constexpr const char* kModelOutputs[] = {"ANGLES", "MOMENT", "POWER", "FORCE"};

// The part after a Plug-in Gait joint output's name ("RKNEEMOMENT" + "M"), or empty.
std::string after_joint_output(const std::string& key) {
  if (key.size() < 2 || (key[0] != 'R' && key[0] != 'L')) return "";
  for (const char* joint : {"HIP", "KNEE", "ANKLE"})
    for (const char* output : kModelOutputs) {
      const std::string name = std::string(joint) + output;
      if (key.compare(1, name.size(), name) == 0 && key.size() > 1 + name.size())
        return key.substr(1 + name.size());
    }
  return "";
}

// The suffix Vicon Nexus appends to every output of a model run under its own name
// ("RAnkleMoment_M", "RFE_MO" for RFEO): the remainder that the most joint outputs share, four or
// more; empty when none. (Keys are squeezed: "_M" is "M".)
std::string model_output_suffix(const std::vector<std::string>& keys) {
  std::map<std::string, std::size_t> count;
  for (const std::string& k : keys)
    if (const std::string rest = after_joint_output(k); !rest.empty() && rest != "V") ++count[rest];
  std::string best;
  std::size_t most = 0;
  for (const auto& [rest, n] : count)
    if (n > most) best = rest, most = n;
  return most >= 4 ? best : "";
}

// The key without the model's suffix: a joint output's ("RANKLEMOMENTM": RANKLEMOMENT) and a
// segment axis point's, three letters, the suffix, then O, A, L or P ("RFEMO": RFEO).
std::string without_model_suffix(const std::string& key, const std::string& suffix) {
  if (after_joint_output(key) == suffix) return key.substr(0, key.size() - suffix.size());
  const std::size_t n = suffix.size();
  if (key.size() == 4 + n && key.compare(3, n, suffix) == 0 &&
      std::string("OALP").find(key.back()) != std::string::npos)
    return key.substr(0, 3) + key.back();
  return key;
}

}  // namespace

std::vector<std::string> marker_keys(const std::vector<std::string>& labels) {
  std::vector<std::string> keys;
  for (const std::string& l : labels) keys.push_back(raw_key(l));
  const std::string prefix = subject_prefix(keys);
  for (std::string& k : keys) {
    if (!prefix.empty() && k.size() > prefix.size() && k.compare(0, prefix.size(), prefix) == 0)
      k.erase(0, prefix.size());
    k = squeezed(k);
  }
  // A bare name the file also has stays that point's (a second model run beside Plug-in Gait's).
  if (const std::string suffix = model_output_suffix(keys); !suffix.empty()) {
    const std::set<std::string> bare(keys.begin(), keys.end());
    for (std::string& k : keys)
      if (const std::string b = without_model_suffix(k, suffix); !bare.count(b)) k = b;
  }
  return keys;
}

}  // namespace og::api
