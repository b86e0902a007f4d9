// Exceptions of kecra. Every message names what was wrong, where, and the offending values.
#pragma once

#include <stdexcept>
#include <string>

namespace kecra {

// Base class of every error kecra throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad input from a user or a file (an option, a model path, a scenario, a pose list): exit status 2.
class InputError : public Error {
 public:
  using Error::Error;
};

// MuJoCo reported an error, or the simulation became unusable (NaN in the state).
class SimulationError : public Error {
 public:
  using Error::Error;
};

// A database file (checkpoints, cache, knowledge graph) could not be opened, read or written:
// the message names the store, the file and SQLite's reason.
class StorageError : public Error {
 public:
  using Error::Error;
};

// Off-screen OpenGL could not be set up or used.
class RenderError : public Error {
 public:
  using Error::Error;
};

}  // namespace kecra
