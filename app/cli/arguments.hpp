// Command-line arguments of `fipsph`, parsed with the standard library only.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace fipsph::cli {

enum class Command { Help, Version, Run, Validate, Ablate, Growth, Resume };

struct Arguments {
  Command command = Command::Help;
  std::string helpTopic;                // "", "run", "validate" or "ablate" for Command::Help
  std::string scenePath;                // empty: the built-in default scene (run only)
  std::string runDir;                   // resume: the run folder to continue
  std::vector<std::string> overrides;   // --set key=value, in order
  std::string outDir;                   // empty: runs/<scene name>
  bool quiet = false;
  bool force = false;                   // --force: write into a non-empty folder that is not a run folder
  std::vector<std::string> models;      // ablate --models a,b,c (empty: all three)
  int iterations = 30;                  // growth --iterations N
  double amplitude = 1e-6;              // growth --amplitude A
  bool restPositions = false;           // growth --rest-positions
};

// A usage error: the message says what was wrong; exit code 2.
class UsageError : public std::runtime_error {
 public:
  UsageError(const std::string& message, std::string topic)
      : std::runtime_error(message), topic_(std::move(topic)) {}
  [[nodiscard]] const std::string& topic() const { return topic_; }  // which usage to hint at

 private:
  std::string topic_;
};

// Throws UsageError for unknown commands or options, a missing option value, a --set without
// '=', or a wrong number of scene arguments.
Arguments parseArguments(const std::vector<std::string>& args);

// Usage text for "" (the program), "run", "validate", "ablate", "growth" or "resume".
std::string usage(const std::string& topic);

}  // namespace fipsph::cli
