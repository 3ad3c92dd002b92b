#pragma once
// Result<T> and Status: how every fallible Facet call reports failure. Errors carry a human-readable message
// (what failed and why, with names); they never throw across a library boundary.
#include <cassert>
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace facet {

/// A failure: one message meant for a person, e.g. "createBuffer: size 0 is not allowed".
struct Error {
    std::string message;
};

/// Builds an Error; reads better at call sites than a brace initializer.
inline Error makeError(std::string message) { return Error{std::move(message)}; }

/// Either a value or an Error. Check ok() (or operator bool) before value().
template <class T>
class [[nodiscard]] Result {
public:
    Result(T value) : m_data(std::move(value)) {}
    Result(Error error) : m_data(std::move(error)) {}

    bool ok() const { return m_data.index() == 0; }
    explicit operator bool() const { return ok(); }

    T& value() & { assert(ok()); return std::get<0>(m_data); }
    const T& value() const& { assert(ok()); return std::get<0>(m_data); }
    T&& value() && { assert(ok()); return std::get<0>(std::move(m_data)); }
    T* operator->() { return &value(); }
    T& operator*() & { return value(); }

    const Error& error() const { assert(!ok()); return std::get<1>(m_data); }
    /// The error message, or an empty string when ok; handy in test assertions.
    std::string message() const { return ok() ? std::string() : error().message; }

private:
    std::variant<T, Error> m_data;
};

/// Success or an Error, for calls that return nothing.
class [[nodiscard]] Status {
public:
    Status() = default;
    Status(Error error) : m_error(std::move(error)) {}

    static Status success() { return Status(); }
    bool ok() const { return !m_error.has_value(); }
    explicit operator bool() const { return ok(); }
    const Error& error() const { assert(!ok()); return *m_error; }
    std::string message() const { return ok() ? std::string() : m_error->message; }

private:
    std::optional<Error> m_error;
};

}  // namespace facet

/// Propagates a failed Status or Result out of the current function (which must return Status or Result<U>).
#define FACET_TRY(expr)                                   \
    do {                                                  \
        auto&& facetTryResult_ = (expr);                  \
        if (!facetTryResult_.ok()) return facetTryResult_.error(); \
    } while (0)
