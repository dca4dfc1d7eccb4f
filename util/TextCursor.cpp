#include "util/TextCursor.h"

#include "util/InputChecks.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace volt {

TextCursor::TextCursor(std::string_view text, std::string file, char comment, Raise raise)
    : text_(text), file_(std::move(file)), comment_(comment), raise_(raise) {}

void TextCursor::skipBlanks(bool newlines) {
    while (at_ < text_.size()) {
        const char c = text_[at_];
        if (comment_ && c == comment_) {
            while (at_ < text_.size() && text_[at_] != '\n') ++at_, ++col_;
        } else if (c == '\n' && newlines) {
            ++at_, ++line_, col_ = 1;
        } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
            ++at_, ++col_;
        } else {
            return;
        }
    }
}

std::string_view TextCursor::take() {
    wordLine_ = line_, wordCol_ = col_;
    const std::size_t start = at_;
    while (at_ < text_.size()) {
        const char c = text_[at_];
        if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v' ||
            (comment_ && c == comment_))
            break;
        ++at_, ++col_;
    }
    return text_.substr(start, at_ - start);
}

std::string_view TextCursor::word() {
    skipBlanks(true);
    return take();
}

std::string_view TextCursor::wordOnLine() {
    skipBlanks(false);
    return take();
}

void TextCursor::skipLine() {
    while (at_ < text_.size() && text_[at_] != '\n') ++at_, ++col_;
    if (at_ < text_.size()) ++at_, ++line_, col_ = 1;
}

std::string_view TextCursor::restOfLine() {
    const std::size_t start = at_;
    while (at_ < text_.size() && text_[at_] != '\n') ++at_, ++col_;
    std::string_view line = text_.substr(start, at_ - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (at_ < text_.size()) ++at_, ++line_, col_ = 1;
    return line;
}

bool TextCursor::moreOnLine() {
    skipBlanks(false);
    return at_ < text_.size() && text_[at_] != '\n';
}

bool TextCursor::atEnd() {
    skipBlanks(true);
    return at_ >= text_.size();
}

double TextCursor::number(const char* what) {
    const std::string_view w = word();
    if (w.empty()) fail(std::string("the file ends where ") + what + " should be");
    return parseNumber(w, what);
}

double TextCursor::numberOnLine(const char* what) {
    const std::string_view w = wordOnLine();
    if (w.empty()) fail(std::string("the line ends where ") + what + " should be");
    return parseNumber(w, what);
}

double TextCursor::parseNumber(std::string_view w, const char* what) const {
    double v = 0.0;
    const char* begin = w.data() + (w[0] == '+' ? 1 : 0);
    const auto [end, ec] = std::from_chars(begin, w.data() + w.size(), v);
    if (ec == std::errc::result_out_of_range) fail(printable(w) + " is too large to be " + what);
    if (ec != std::errc() || end != w.data() + w.size())
        fail(printable(w) + " is not a number (" + what + ")");
    if (!std::isfinite(v)) fail(printable(w) + " is not a finite number (" + what + ")");
    return v;
}

long long TextCursor::integer(const char* what, long long lo, long long hi) {
    const std::string_view w = word();
    if (w.empty()) fail(std::string("the file ends where ") + what + " should be");
    return parseInteger(w, what, lo, hi);
}

long long TextCursor::integerOnLine(const char* what, long long lo, long long hi) {
    const std::string_view w = wordOnLine();
    if (w.empty()) fail(std::string("the line ends where ") + what + " should be");
    return parseInteger(w, what, lo, hi);
}

long long TextCursor::parseInteger(std::string_view w, const char* what, long long lo, long long hi) const {
    long long v = 0;
    const char* begin = w.data() + (w[0] == '+' ? 1 : 0);
    const auto [end, ec] = std::from_chars(begin, w.data() + w.size(), v);
    if (ec != std::errc() || end != w.data() + w.size())
        fail(printable(w) + " is not a whole number (" + what + ")");
    if (v < lo || v > hi)
        fail(std::string(what) + " " + std::to_string(v) + " is out of range (" + std::to_string(lo) +
             " to " + std::to_string(hi) + ")");
    return v;
}

std::string TextCursor::where() const {
    return file_ + ":" + std::to_string(wordLine_) + ":" + std::to_string(wordCol_) + ": ";
}

void TextCursor::fail(const std::string& what) const {
    raise_(where() + what);
    std::abort();  // a Raise that returned
}

}  // namespace volt
