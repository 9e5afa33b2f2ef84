#pragma once
// What a refusal says: the message of the exception a call throws, for the tests that check that a bad
// value is refused and named. Header-only, shared by the test executables that need it.

#include <QString>

#include <exception>

namespace posicast::test {

// The what() of the Error that f() throws; empty when it throws none. An exception of another type goes
// on up, and QtTest fails the test with it.
template <typename Error = std::exception, typename F>
QString messageOf(F&& f)
{
    try {
        f();
    } catch (const Error& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

} // namespace posicast::test
