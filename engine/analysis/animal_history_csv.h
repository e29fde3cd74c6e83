#pragma once
// Digitised animal joint-angle histories (the seed's 9.5: the cockroach's joint angles from
// video, laid over the robot's). The file is CSV text:
//
//   # comment lines start with '#'; blank lines are skipped
//   t_s,RF.gamma,RF.beta,RF.cf
//   0.00,-80.1,5.2,45.0
//   0.01,-79.6,5.9,46.2
//
// The first column is the time in seconds, increasing; every other column names one joint
// (<LEG>.<joint>, each at most once) and holds its angle in degrees, in the cockroach
// convention (the seed's equation 46). Any subset of joints; at least two rows. Every problem
// is an InputError at the file's line and column.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace blaberus::analysis {

struct AnimalHistory {
  std::filesystem::path file;
  std::vector<double> t;                               // [s]
  std::map<std::string, std::vector<double>> angles;   // joint -> [deg], cockroach convention
  std::map<std::string, int> column_line;              // joint -> the header line (for messages)
};

// Reads the file; `joints` are the names a column may take (the robot's joints), so a column
// naming anything else is refused with the nearest name as a hint.
AnimalHistory read_animal_history_csv(const std::filesystem::path& file, const std::vector<std::string>& joints);

}  // namespace blaberus::analysis
