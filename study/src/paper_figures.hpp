#pragma once
// The figures the paper published for its computational study (Manara, Artoni, Gabiccini:
// CPU seconds on an i7-5500U with CasADi + Ipopt), as data: the study's report prints them
// beside ours.

namespace stride::study::paper {

struct Reference {
  const char* cpu_s;
  const char* iterations;
};
inline constexpr Reference kReference{"300", "671"};

/// Tables 2-4, "stage 1 + stage 2 = total": [kappa' = kappa, kappa/2, kappa/4]
/// [N' = 75, 100, 125][vhat' = vhat, 2 vhat, 4 vhat].
inline constexpr const char* kTwoStageTables[3][3][3] = {
    {{"32 + 110 = 142", "34 + 33 = 67", "20 + 125 = 145"},
     {"97 + 82 = 179", "87 + 21 = 108", "19 + 51 = 70"},
     {"63 + 27 = 90", "74 + 50 = 124", "76 + 74 = 120"}},
    {{"37 + 372 = 409", "19 + 57 = 76", "16 + 51 = 67"},
     {"230 + 60 = 290", "28 + 16 = 44", "15 + 68 = 83"},
     {"FAILED", "82 + 22 = 104", "20 + 65 = 85"}},
    {{"55 + 41 = 96", "73 + 28 = 101", "11 + 71 = 82"},
     {"194 + 35 = 229", "35 + 120 = 155", "46 + 60 = 106"},
     {"FAILED", "72 + 28 = 100", "22 + 317 = 339"}}};

inline constexpr const char* kMeanSaving = "54.5 %";
inline constexpr const char* kBestCell = "N' = 100, kappa/2, 2 vhat: 85.3 %";

/// Tables 5-6: the other slopes, single stage and two-stage (N' = N/2, kappa/2, 2 vhat).
struct OtherSlope {
  const char* table;
  const char* label;
  const char* single;
  const char* two_stage;
};
inline constexpr OtherSlope kOtherSlopes[] = {{"T5", "pi/60", "403", "31 + 60 = 91"},
                                              {"T6", "pi/15", "494", "32 + 43 = 75"}};

/// The paper's best two-stage figure at each slope, as time / single stage, beside our auto
/// cell of that slope.
struct BestTwoStage {
  const char* auto_id;
  const char* label;
  const char* text;
};
inline constexpr BestTwoStage kBestTwoStage[] = {
    {"auto_pi30", "pi/30", "N' = 100, kappa/2, 2 vhat: 44 / 300 s = 14.7 %"},
    {"auto_pi60", "pi/60", "91 / 403 s = 22.6 %"},
    {"auto_pi15", "pi/15", "75 / 494 s = 15.2 %"}};

}  // namespace stride::study::paper
