// Errors as values: every fallible core function returns Result<T>, never throws or asserts.
#pragma once
#include <string>
#include <utility>
#include <variant>

namespace curvedit::core {

/// A human-readable reason, e.g. "knots[5] = 2 < knots[4] = 3: knots must not decrease".
struct Error {
    std::string message;
};

/// Either a T or an Error. Access value() only after checking ok().
template <class T>
class Result {
public:
    Result(T value) : m_v(std::move(value)) {}
    Result(Error error) : m_v(std::move(error)) {}

    bool ok() const { return m_v.index() == 0; }
    explicit operator bool() const { return ok(); }

    const T& value() const& { return std::get<0>(m_v); }
    T& value() & { return std::get<0>(m_v); }
    T&& value() && { return std::get<0>(std::move(m_v)); }
    const T* operator->() const { return &std::get<0>(m_v); }
    T* operator->() { return &std::get<0>(m_v); }
    const T& operator*() const { return value(); }

    const Error& error() const { return std::get<1>(m_v); }

private:
    std::variant<T, Error> m_v;
};

/// For operations that produce nothing but can fail.
struct Ok {};
using Status = Result<Ok>;

inline Error makeError(std::string message) { return Error{std::move(message)}; }

}  // namespace curvedit::core
