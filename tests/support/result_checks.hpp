// Qt Test checks of a triaxcal::Result: OK(r) passes when it holds a value (printing the error
// otherwise), REFUSED_WITH(r, part) when it holds an error whose message contains `part`.
#pragma once

#include <QTest>

#include <string>
#include <string_view>

namespace triaxcal::test {

inline bool contains(const std::string& text, std::string_view part) {
    return text.find(part) != std::string::npos;
}

} // namespace triaxcal::test

#define REFUSED_WITH(result, part)                                                                 \
    do {                                                                                           \
        const auto& r_ = (result);                                                                 \
        QVERIFY2(!r_.ok(), "expected a refusal");                                                  \
        QVERIFY2(::triaxcal::test::contains(r_.error().message, part),                             \
                 r_.error().message.c_str());                                                      \
    } while (false)

#define OK(result)                                                                                 \
    do {                                                                                           \
        const auto& r_ = (result);                                                                 \
        QVERIFY2(r_.ok(), r_ ? "" : r_.error().message.c_str());                                   \
    } while (false)
