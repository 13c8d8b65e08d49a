// Result<T>: a value or an Error with a message that tells the user what to fix.
// The engine reports every error a user can cause (bad input, too few positions, a fit that
// does not converge) as a value of this type, never as an assert or an exception.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace triaxcal {

struct Error {
    std::string message;
};

template <class T> class Result {
public:
    Result(T value) : v_(std::move(value)) {} // NOLINT(google-explicit-constructor)
    Result(Error error) : v_(std::move(error)) {} // NOLINT(google-explicit-constructor)

    bool ok() const { return v_.index() == 0; }
    explicit operator bool() const { return ok(); }

    const T& value() const& { return std::get<0>(v_); }
    T& value() & { return std::get<0>(v_); }
    T&& value() && { return std::get<0>(std::move(v_)); }
    const T& operator*() const& { return value(); }
    T& operator*() & { return value(); }
    const T* operator->() const { return &value(); }
    T* operator->() { return &value(); }

    const Error& error() const { return std::get<1>(v_); }

private:
    std::variant<T, Error> v_;
};

inline Error make_error(std::string message) { return Error{std::move(message)}; }

} // namespace triaxcal
