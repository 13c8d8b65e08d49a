// The MEMS board over its serial protocol TXB/1 (FORMATS.md §5): a MemsBoard that talks to an
// injected ByteTransport (a QSerialPort, or the emulator in virtual time in tests).
//
// record() streams frames until `seconds` of samples are accounted for (received or lost in
// gaps), then STOPs and keeps the frames that arrive before the STOP reply. It never throws
// away data: a silent board (no frame for `silence_timeout`, 1 s by default, while started), a
// port that disappears or a stop request end the record early with MemsRecord::fault (or
// `cancelled`) set and everything decoded before kept. Frames whose CRC fails are dropped and
// counted; every seq jump is a MemsRecord::Gap sized from the board ticks (txb::estimate_gaps);
// frames the STOP reply says were sent but that never arrived after the last received one are a
// final gap.
//
// Threading: used from one thread (a QThread or the main thread, see byte_transport.hpp). No
// call blocks longer than its timeout; record() checks its stop_token at every poll
// (`poll`, 20 ms by default) and then waits at most `cancel_reply` (30 ms) for the STOP reply,
// so a stop is honoured within about 50 ms.
#pragma once

#include <triaxcal/rig/byte_transport.hpp>
#include <triaxcal/rig/instruments.hpp>

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

namespace triaxcal::rig {

struct SerialBoardTimeouts {
    std::chrono::milliseconds reply{1000};      ///< for the reply line of a command
    std::chrono::milliseconds silence{1000};    ///< no frame this long while started: a fault
    std::chrono::milliseconds poll{20};         ///< read granularity: how soon a stop is seen
    std::chrono::milliseconds cancel_reply{30}; ///< wait for the STOP reply after a stop or fault
};

struct SerialBoardSettings {
    std::string port;  ///< e.g. "/dev/ttyACM0"
    int baud = 921600; ///< FORMATS.md §5 default
    SerialBoardTimeouts timeouts;
};

class SerialMemsBoard final : public MemsBoard {
public:
    explicit SerialMemsBoard(std::unique_ptr<ByteTransport> transport,
                             SerialBoardTimeouts timeouts = {});
    ~SerialMemsBoard() override;
    SerialMemsBoard(const SerialMemsBoard&) = delete;
    SerialMemsBoard& operator=(const SerialMemsBoard&) = delete;

    Result<MemsIdentity> identity() override;
    /// TXB/1 has no capability query: the range and ODR last reported by the board.
    MemsCapabilities capabilities() const override;
    Result<MemsSettings> settings() override;
    Result<double> set_range(double range_g) override;
    Result<double> set_odr(double odr_hz) override;
    Result<MemsRecord> record(double seconds, std::stop_token stop) override;

    /// Closes the port, opens it again, stops a stream the board may still be sending and
    /// queries the identity and settings afresh (after a fault, or a board that was replugged).
    Result<MemsIdentity> reconnect();
    bool is_open() const;
    const ByteTransport& transport() const { return *transport_; }

private:
    Result<bool> ensure_open();
    Result<bool> stop_stream(std::chrono::milliseconds timeout);
    Result<std::string> command(std::string_view line);
    Result<std::string> wait_reply(std::string_view what);
    Result<MemsSettings> query_settings();
    std::string where() const; ///< "MEMS board on /dev/ttyACM0"
    Error port_gone(const std::string& doing, const std::string& why);

    std::unique_ptr<ByteTransport> transport_;
    SerialBoardTimeouts timeouts_;
    std::vector<std::uint8_t> input_; ///< bytes read but not yet used (command mode)
    bool synced_ = false;             ///< the board is known to be in command mode
    std::optional<MemsIdentity> identity_;
    std::optional<MemsSettings> settings_;
};

/// The factory function registered for serial MEMS boards: a QSerialPort transport.
std::unique_ptr<MemsBoard> make_serial_mems_board(const SerialBoardSettings& settings);
/// The same over an injected transport (tests, the in-process emulator).
std::unique_ptr<MemsBoard> make_serial_mems_board(std::unique_ptr<ByteTransport> transport,
                                                  SerialBoardTimeouts timeouts = {});

} // namespace triaxcal::rig
