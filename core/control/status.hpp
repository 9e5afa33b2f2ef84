#pragma once
// One way to fail on design-time paths that do not throw (readers, validation): a Status is ok or holds
// an Error naming what was wrong (the key, as the file or flag spells it) and why; Expected<T> is a value
// or such an Error. Messages are built by message(), which prints numbers with numberText.

#include "core/control/number_text.hpp"

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>

namespace posicast::control {

namespace detail {
inline void appendPart(std::string& out, std::string_view text) { out += text; }
inline void appendPart(std::string& out, const char* text) { out += text; }
inline void appendPart(std::string& out, const std::string& text) { out += text; }
inline void appendPart(std::string& out, char c) { out += c; }
template <class Number, std::enable_if_t<std::is_arithmetic_v<Number> && !std::is_same_v<Number, char>
                                             && !std::is_same_v<Number, bool>, int> = 0>
void appendPart(std::string& out, Number value)
{
    out += numberText(value);
}
} // namespace detail

// The one message helper: text parts as they are, numbers through numberText.
// message("sampleRateHz: ", 1e9, " is above ", 1e4) == "sampleRateHz: 1e+09 is above 10000".
template <class... Parts>
std::string message(const Parts&... parts)
{
    std::string out;
    (detail::appendPart(out, parts), ...);
    return out;
}

struct Error {
    std::string key;   // what was wrong, as the file or flag spells it ("parameters.hubFrictionNmS"); may be empty
    std::string why;   // "1e+308 is outside [0, 10] N·m·s"

    std::string text() const { return key.empty() ? why : key + ": " + why; }
};

class [[nodiscard]] Status {
public:
    Status() = default;   // ok
    static Status failure(std::string key, std::string why) { return Status(Error{std::move(key), std::move(why)}); }

    bool ok() const noexcept { return !m_error; }
    explicit operator bool() const noexcept { return ok(); }
    const Error& error() const { return *m_error; }

    // The key seen from an enclosing object: within("parameters") turns "gravity" into "parameters.gravity".
    Status within(std::string_view path) const
    {
        if (ok() || path.empty())
            return *this;
        Error e = *m_error;
        e.key = e.key.empty() ? std::string(path) : std::string(path) + "." + e.key;
        return Status(std::move(e));
    }

    // For callers that report failure by exception: std::invalid_argument with text().
    void orThrow() const
    {
        if (m_error)
            throw std::invalid_argument(m_error->text());
    }

private:
    explicit Status(Error e) : m_error(std::move(e)) {}
    std::optional<Error> m_error;
};

template <class T>
class [[nodiscard]] Expected {
public:
    Expected(T value) : m_value(std::move(value)) {}                       // NOLINT: implicit by design
    Expected(const Status& failed) : m_value(failed.error()) {}            // NOLINT: a failed Status
    static Expected failure(std::string key, std::string why) { return Expected(Status::failure(std::move(key), std::move(why))); }

    bool ok() const noexcept { return std::holds_alternative<T>(m_value); }
    explicit operator bool() const noexcept { return ok(); }
    const T& value() const& { return std::get<T>(m_value); }
    T&& value() && { return std::get<T>(std::move(m_value)); }
    const Error& error() const { return std::get<Error>(m_value); }
    Status status() const { return ok() ? Status() : Status::failure(error().key, error().why); }

private:
    std::variant<T, Error> m_value;
};

} // namespace posicast::control
