#pragma once
// How a command of either program ends with a chosen exit status after printing its message.
namespace auger::cli {

/// Thrown by a command to end with this exit status after it has printed its message.
struct CommandExit {
  int code;
};

}  // namespace auger::cli
