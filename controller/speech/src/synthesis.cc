#include "rad/speech/synthesis.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace rad::speech {

bool RunQuietly(const std::vector<std::string>& argv) {
  std::cout.flush();  // the child must not inherit (and print again) what is buffered
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) return false;
  if (pid == 0) {
    std::vector<char*> args;
    args.reserve(argv.size() + 1);
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const int null = ::open("/dev/null", O_WRONLY);  // their chatter is not ours
    if (null >= 0) {
      ::dup2(null, STDOUT_FILENO);
      ::dup2(null, STDERR_FILENO);
    }
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

std::optional<Audio> Speak(const std::string& text, const std::string& wav_path,
                           const std::string& voice, int speed_wpm) {
  const std::string raw = wav_path + ".espeak.wav";  // espeak-ng's own rate, 22.05 kHz
  // sox -R: its dither seeded the same every time, so the same text gives the same samples (and
  // an evaluation the same figures) from one run to the next.
  if (!RunQuietly({"espeak-ng", "-v", voice, "-s", std::to_string(speed_wpm), "-w", raw, text}) ||
      !RunQuietly({"sox", "-R", raw, "-r", "16000", "-c", "1", "-b", "16", wav_path, "pad", "0.3",
                   "0.3"})) {
    return std::nullopt;
  }
  std::remove(raw.c_str());
  return ReadWav(wav_path);
}

}  // namespace rad::speech
