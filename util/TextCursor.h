#pragma once
// Reading a text format word by word, knowing where each word stands, so that every error is
// "file:line:col: message", thrown as the reader's own error type. Numbers must be whole words
// that parse completely and are finite.
//
//   volt::TextCursor in(text, "model.off", '#', [](const std::string& m) { throw MeshError(m); });
//   if (in.word() != "OFF") in.fail("not an OFF file");
//   const double x = in.number("an x coordinate");
//   const long long n = in.integer("a vertex count", 0, in.remaining());

#include <cstdint>
#include <string>
#include <string_view>

namespace volt {

class TextCursor {
public:
    /// Throws its message ("file:line:col: what"); must not return.
    using Raise = void (*)(const std::string& message);

    /// `comment`: a character that starts a comment to the end of the line (0 for none).
    TextCursor(std::string_view text, std::string file, char comment, Raise raise);

    /// The next word (empty at the end); skips blanks, newlines and comments.
    std::string_view word();
    /// The next word on this line only (empty at the line's end).
    std::string_view wordOnLine();
    /// Skips the rest of the current line.
    void skipLine();
    /// The rest of the current line, without its end; the next line begun.
    std::string_view restOfLine();
    /// Whether a word is left on the current line.
    bool moreOnLine();
    bool atEnd();

    double number(const char* what);
    /// A number that must stand on the current line.
    double numberOnLine(const char* what);
    long long integer(const char* what, long long lo, long long hi);
    /// A whole number that must stand on the current line.
    long long integerOnLine(const char* what, long long lo, long long hi);

    /// Bytes after the cursor.
    std::size_t remaining() const { return text_.size() - at_; }
    std::size_t offset() const { return at_; }

    /// Raises "file:line:col: what" at the last word read (or the cursor, before any).
    [[noreturn]] void fail(const std::string& what) const;
    /// "file:line:col: " of the last word.
    std::string where() const;

private:
    void skipBlanks(bool newlines);
    std::string_view take();
    double parseNumber(std::string_view w, const char* what) const;
    long long parseInteger(std::string_view w, const char* what, long long lo, long long hi) const;

    std::string_view text_;
    std::string file_;
    char comment_;
    Raise raise_;
    std::size_t at_ = 0;
    int line_ = 1, col_ = 1;          // of the cursor
    int wordLine_ = 1, wordCol_ = 1;  // of the last word
};

}  // namespace volt
