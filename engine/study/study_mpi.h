#pragma once
// A study under MPI (`mpirun -np N blaberus study run STUDY --mpi`): rank 0 checks the study and
// makes its folder, then hands variants to the ranks as they free up (itself included), each rank
// running its variant as a child process as a local study does; rank 0 writes the summary. Every
// rank returns the study's exit code. Built only when CMake found MPI; otherwise InputError.
#include <filesystem>

#include "study/study_runner.h"

namespace blaberus::study {

int run_study_mpi(const std::filesystem::path& file, const StudyOptions& options);

}  // namespace blaberus::study
