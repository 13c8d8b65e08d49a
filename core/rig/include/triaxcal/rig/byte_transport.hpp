// A byte stream to an instrument, apart from the protocol spoken over it (STYLE.md
// "Instruments": protocol apart from transport, as scopehal's SCPITransport and libsigrok's
// serial backends). The TXB/1 board driver talks to a ByteTransport; the real one is a
// QSerialPort (a USB CDC port, or one end of a pseudo-terminal pair), the in-process one
// (sim/txb_board_emulator.hpp) runs the board emulator in virtual time.
//
// A transport is used from one thread; every call returns within its timeout. The QSerialPort
// one must be opened, used and closed on the same thread, one that runs Qt (a QThread or the
// main thread), because QSerialPort is a QObject.
#pragma once

#include <triaxcal/engine/result.hpp>

#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace triaxcal::rig {

enum class IoStatus {
    ok,      ///< bytes moved
    timeout, ///< nothing within the timeout
    gone,    ///< the port disappeared (unplugged, the pty pair closed); the transport is closed
    error,   ///< another I/O error; `message` says which
};

struct IoResult {
    IoStatus status = IoStatus::ok;
    std::string message; ///< for gone and error: what the system said
};

class ByteTransport {
public:
    virtual ~ByteTransport() = default;
    /// What to call the port in messages, e.g. "/dev/ttyACM0".
    virtual std::string name() const = 0;
    virtual Result<bool> open() = 0;
    virtual void close() = 0;
    virtual bool is_open() const = 0;
    /// Writes every byte, waiting at most `timeout` for them to leave.
    virtual IoResult write(std::span<const std::uint8_t> bytes,
                           std::chrono::milliseconds timeout) = 0;
    /// Appends the bytes available to `out`, waiting at most `timeout` for the first.
    virtual IoResult read(std::vector<std::uint8_t>& out, std::chrono::milliseconds timeout) = 0;
    /// The clock the timeouts run on; the emulated transport runs a virtual one, so watchdogs
    /// built on it can be tested without waiting.
    virtual std::chrono::steady_clock::time_point now() const {
        return std::chrono::steady_clock::now();
    }
};

struct SerialPortSettings {
    std::string port; ///< "/dev/ttyACM0", "/dev/pts/3", "COM3"
    int baud = 921600;
};

/// A serial port through QSerialPort, 8N1 without flow control. QSerialPort::ResourceError
/// (and the read error a hung-up pty gives) make the port "gone".
std::unique_ptr<ByteTransport> make_serial_transport(const SerialPortSettings& settings);

} // namespace triaxcal::rig
