#include "line_reader.hpp"

#include <histedit.h>
#include <unistd.h>

#include <cerrno>
#include <clocale>
#include <csignal>
#include <cstddef>
#include <cstdlib>
#include <cwchar>
#include <iostream>

namespace yagi::cli {

namespace {

constexpr const char* kPrompt = "yagi> ";
constexpr const char* kContinuationPrompt = "  ... ";

std::string strip_newline(std::string line) {
  if (!line.empty() && line.back() == '\n') line.pop_back();
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return line;
}

/// Lines of std::cin, with a prompt on stderr when stdin is a terminal.
class StreamReader : public LineReader {
 public:
  explicit StreamReader(bool prompt) : prompt_(prompt) {}

  ReadResult read(bool continuation) override {
    if (prompt_) std::cerr << (continuation ? kContinuationPrompt : kPrompt) << std::flush;
    std::string line;
    if (!std::getline(std::cin, line)) return {ReadResult::Kind::kEnd, ""};
    return {ReadResult::Kind::kLine, strip_newline(std::move(line))};
  }

 private:
  bool prompt_;
};

volatile std::sig_atomic_t g_prompt_interrupted = 0;

extern "C" void on_prompt_interrupt(int) { g_prompt_interrupted = 1; }

/// The editor's way to read a character (EL_GETCFN): one byte at a time, so nothing is read
/// ahead of the line (a setting action's answer is read from std::cin after it). On Ctrl-C,
/// read() fails with EINTR (the handler is installed without SA_RESTART); the character is then
/// a newline, which ends el_gets() normally, terminal modes restored, and the reader sees the
/// flag and drops the line.
int read_character(EditLine* /*editor*/, wchar_t* out) {
  std::mbstate_t state{};
  while (true) {
    char byte = 0;
    const ssize_t count = ::read(STDIN_FILENO, &byte, 1);
    if (count == 0) return 0;  // end of input
    if (count < 0) {
      if (errno != EINTR) return -1;
      if (g_prompt_interrupted == 0) continue;  // another signal: keep reading
      *out = L'\n';
      return 1;
    }
    wchar_t character = 0;
    const size_t used = std::mbrtowc(&character, &byte, 1, &state);
    if (used == static_cast<size_t>(-2)) continue;  // the middle of a multibyte character
    if (used == static_cast<size_t>(-1)) character = static_cast<unsigned char>(byte);
    *out = character;
    return 1;
  }
}

/// Ctrl-C while the editor waits: the handler only notes it (see read_character).
class PromptSignals {
 public:
  PromptSignals() {
    g_prompt_interrupted = 0;
    struct sigaction action {};
    action.sa_handler = on_prompt_interrupt;
    sigemptyset(&action.sa_mask);
    action.sa_flags = 0;
    sigaction(SIGINT, &action, &previous_);
  }
  ~PromptSignals() { sigaction(SIGINT, &previous_, nullptr); }
  PromptSignals(const PromptSignals&) = delete;
  PromptSignals& operator=(const PromptSignals&) = delete;

 private:
  struct sigaction previous_ {};
};

/// libedit (BSD licence): emacs keys by default, ~/.editrc honoured, history kept in a file.
class EditorReader : public LineReader {
 public:
  explicit EditorReader(std::string history_path) : history_path_(std::move(history_path)) {
    std::setlocale(LC_CTYPE, "");  // multibyte (UTF-8) editing
    history_ = history_init();
    HistEvent event;
    history(history_, &event, H_SETSIZE, 1000);
    history(history_, &event, H_SETUNIQUE, 1);
    if (!history_path_.empty()) history(history_, &event, H_LOAD, history_path_.c_str());
    editor_ = el_init("yagi", stdin, stderr, stderr);
    el_set(editor_, EL_CLIENTDATA, this);
    el_set(editor_, EL_PROMPT, &EditorReader::prompt);
    el_set(editor_, EL_EDITOR, "emacs");
    el_set(editor_, EL_HIST, history, history_);
    el_set(editor_, EL_GETCFN, &read_character);
    el_source(editor_, nullptr);
  }

  ~EditorReader() override {
    HistEvent event;
    if (!history_path_.empty()) history(history_, &event, H_SAVE, history_path_.c_str());
    el_end(editor_);
    history_end(history_);
  }
  EditorReader(const EditorReader&) = delete;
  EditorReader& operator=(const EditorReader&) = delete;

  ReadResult read(bool continuation) override {
    continuation_ = continuation;
    int count = 0;
    const char* text = nullptr;
    {
      PromptSignals signals;
      text = el_gets(editor_, &count);
      if (g_prompt_interrupted != 0) return {ReadResult::Kind::kInterrupted, ""};
    }
    if (text == nullptr || count <= 0) {
      std::cerr << "\n";  // leave the prompt's line
      return {ReadResult::Kind::kEnd, ""};
    }
    std::string line = strip_newline(text);
    if (line.find_first_not_of(" \t") != std::string::npos) {
      HistEvent event;
      history(history_, &event, H_ENTER, line.c_str());
    }
    return {ReadResult::Kind::kLine, std::move(line)};
  }

 private:
  static char* prompt(EditLine* editor) {
    void* data = nullptr;
    el_get(editor, EL_CLIENTDATA, &data);
    const auto* self = static_cast<const EditorReader*>(data);
    // libedit's prototype wants a non-const char*; it only reads the text.
    return const_cast<char*>(self->continuation_ ? kContinuationPrompt : kPrompt);
  }

  std::string history_path_;
  History* history_ = nullptr;
  EditLine* editor_ = nullptr;
  bool continuation_ = false;
};

}  // namespace

std::unique_ptr<LineReader> make_line_reader(const std::string& history_path) {
  const bool terminal = isatty(STDIN_FILENO) != 0;
  if (terminal && isatty(STDERR_FILENO) != 0) return std::make_unique<EditorReader>(history_path);
  return std::make_unique<StreamReader>(terminal);
}

std::string default_history_path() {
  if (const char* configured = std::getenv("YAGI_HISTORY")) return configured;
  const char* home = std::getenv("HOME");
  return home != nullptr && *home != '\0' ? std::string(home) + "/.yagi_history" : "";
}

}  // namespace yagi::cli
