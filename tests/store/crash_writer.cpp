// store_crash_writer DB: the child process of test_store_crash. Opens (creating if needed) the
// database, sets up the "crash" session in one transaction unless it exists, then records the
// session's points in plan order as fast as it can, printing "committed <position> <frequency
// index> <attempt>" after each commit, until none is left ("done", exit 0). It is SIGKILLed at
// random moments and restarted; everything it prints must be in the database afterwards.
#include "store_fixture.hpp"

#include <QCoreApplication>

#include <cstdio>

using namespace triaxcal;
using namespace triaxcal::store;
using namespace triaxcal::store::testing;

namespace {

constexpr int raw_bytes = 64 * 1024;

int fail(const std::string& message) {
    std::fprintf(stderr, "store_crash_writer: %s\n", message.c_str());
    return 1;
}

} // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    if (argc != 2) {
        return fail("usage: store_crash_writer DB");
    }
    auto db = Database::open(QString::fromLocal8Bit(argv[1]));
    if (!db) {
        return fail(db.error().message);
    }
    auto existing = find_session(*db, "crash");
    if (!existing) {
        return fail(existing.error().message);
    }
    std::int64_t session_id = 0;
    if (*existing) {
        session_id = (*existing)->id;
    } else {
        auto created = db->transaction([&]() -> Result<std::int64_t> {
            auto s = seed(*db, "crash", 2, 4, {10, 20, 40, 80, 160, 320, 640, 1280});
            if (!s) {
                return s.error();
            }
            auto running =
                set_session_state(*db, tester("crash test"), s->session_id, SessionState::running);
            if (!running) {
                return running.error();
            }
            return s->session_id;
        });
        if (!created) {
            return fail(created.error().message);
        }
        session_id = *created;
    }
    std::printf("ready\n");
    std::fflush(stdout);
    for (;;) {
        auto next = next_point(*db, session_id);
        if (!next) {
            return fail(next.error().message);
        }
        if (!*next) {
            break;
        }
        auto point = make_point(*db, session_id, **next, raw_bytes);
        if (!point) {
            return fail(point.error().message);
        }
        auto id = insert_point(*db, tester("measured"), *point);
        if (!id) {
            return fail(id.error().message);
        }
        std::printf("committed %d %d %d\n", (*next)->position_index, (*next)->frequency_index,
                    (*next)->attempt);
        std::fflush(stdout);
    }
    auto session = get_session(*db, session_id);
    if (!session) {
        return fail(session.error().message);
    }
    if (session->state == SessionState::running) {
        if (auto done = set_session_state(*db, tester("all points measured"), session_id,
                                          SessionState::completed);
            !done) {
            return fail(done.error().message);
        }
    }
    std::printf("done\n");
    std::fflush(stdout);
    return 0;
}
