// Error types thrown at cavern's edges (config, asset and track readers, CLI); never inside the frame loop.
#pragma once

#include <stdexcept>
#include <string>

namespace cavern {

// A user-facing error: what() is a complete message that says what is wrong and what to do.
class Error : public std::runtime_error {
public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// An error in an input file. what() is "file:line: path: problem" followed by the advice.
class InputError : public Error {
public:
  InputError(std::string file, int line, std::string path, std::string problem)
      : Error(compose(file, line, path, problem)), mFile(std::move(file)), mLine(line),
        mPath(std::move(path)), mProblem(std::move(problem)) {}

  const std::string& file() const noexcept { return mFile; }
  int line() const noexcept { return mLine; }            // 1-based; 0 when unknown
  const std::string& path() const noexcept { return mPath; }  // JSON pointer or element path
  const std::string& problem() const noexcept { return mProblem; }

private:
  static std::string compose(const std::string& file, int line, const std::string& path,
                             const std::string& problem) {
    std::string s = file;
    if (line > 0) s += ":" + std::to_string(line);
    if (!path.empty()) s += ": " + path;
    s += ": " + problem;
    return s;
  }
  std::string mFile;
  int mLine;
  std::string mPath;
  std::string mProblem;
};

}  // namespace cavern
