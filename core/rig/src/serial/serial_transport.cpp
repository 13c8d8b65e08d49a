// ByteTransport over QSerialPort (byte_transport.hpp). Used without an event loop: reads wait in
// QSerialPort::waitForReadyRead, which polls the descriptor itself, with the caller's timeout.
#include <triaxcal/rig/byte_transport.hpp>

#include <QFileInfo>
#include <QSerialPort>

namespace triaxcal::rig {

namespace {

class SerialTransport final : public ByteTransport {
public:
    explicit SerialTransport(SerialPortSettings settings) : settings_(std::move(settings)) {}
    ~SerialTransport() override { close(); }
    SerialTransport(const SerialTransport&) = delete;
    SerialTransport& operator=(const SerialTransport&) = delete;

    std::string name() const override { return settings_.port; }

    Result<bool> open() override {
        close();
        if (settings_.port.empty()) {
            return make_error("no serial port given; name the board's port, e.g. /dev/ttyACM0");
        }
        if (settings_.baud <= 0) {
            return make_error(settings_.port + ": baud rate " + std::to_string(settings_.baud) +
                              " is not a baud rate");
        }
        port_ = std::make_unique<QSerialPort>();
        port_->setPortName(QString::fromStdString(settings_.port));
        port_->setBaudRate(settings_.baud);
        port_->setDataBits(QSerialPort::Data8);
        port_->setParity(QSerialPort::NoParity);
        port_->setStopBits(QSerialPort::OneStop);
        port_->setFlowControl(QSerialPort::NoFlowControl);
        if (!port_->open(QIODevice::ReadWrite)) {
            const std::string why = port_->errorString().toStdString();
            port_.reset();
            return make_error("cannot open serial port " + settings_.port + " (" + why +
                              "): check the port name and that no other program holds it");
        }
        return true;
    }

    void close() override {
        if (port_) {
            port_->close();
            port_.reset();
        }
    }

    bool is_open() const override { return port_ != nullptr; }

    IoResult write(std::span<const std::uint8_t> bytes,
                   std::chrono::milliseconds timeout) override {
        if (!port_) {
            return {IoStatus::error, settings_.port + " is not open"};
        }
        const auto n = static_cast<qint64>(bytes.size());
        if (port_->write(reinterpret_cast<const char*>(bytes.data()), n) != n) {
            return failure();
        }
        const auto deadline = now() + timeout;
        while (port_->bytesToWrite() > 0) {
            const auto left =
                std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now());
            if (left.count() <= 0) {
                return {IoStatus::timeout, settings_.port + ": bytes could not be sent within " +
                                               std::to_string(timeout.count()) + " ms"};
            }
            if (!port_->waitForBytesWritten(static_cast<int>(left.count()))) {
                if (const IoResult r = failure(); r.status != IoStatus::timeout) {
                    return r;
                }
            }
        }
        return {};
    }

    IoResult read(std::vector<std::uint8_t>& out, std::chrono::milliseconds timeout) override {
        if (!port_) {
            return {IoStatus::error, settings_.port + " is not open"};
        }
        if (port_->bytesAvailable() == 0) {
            port_->waitForReadyRead(static_cast<int>(std::max<long long>(0, timeout.count())));
        }
        const QByteArray bytes = port_->readAll();
        out.insert(out.end(), bytes.begin(), bytes.end());
        const IoResult r = failure();
        if (r.status != IoStatus::timeout) {
            return r;
        }
        return bytes.isEmpty() ? IoResult{IoStatus::timeout, {}} : IoResult{};
    }

private:
    /// The port's error state as an IoResult (timeout when there is none); a port that went is
    /// closed.
    IoResult failure() {
        const QSerialPort::SerialPortError e = port_->error();
        if (e == QSerialPort::NoError || e == QSerialPort::TimeoutError) {
            port_->clearError();
            return {IoStatus::timeout, {}};
        }
        std::string why = port_->errorString().toStdString();
        // A USB port that is unplugged gives ResourceError; a pseudo-terminal whose other side
        // closed gives a read error with a stale errno (QSerialPort reads 0 bytes, a hang-up).
        // Neither recovers: the port has to be opened again.
        if (e == QSerialPort::ResourceError || e == QSerialPort::ReadError) {
            if (!QFileInfo::exists(QString::fromStdString(settings_.port))) {
                why = "the device node no longer exists";
            } else if (e == QSerialPort::ReadError) {
                why = "hang-up: " + why;
            }
            close();
            return {IoStatus::gone, why};
        }
        port_->clearError();
        return {IoStatus::error, why};
    }

    SerialPortSettings settings_;
    std::unique_ptr<QSerialPort> port_;
};

} // namespace

std::unique_ptr<ByteTransport> make_serial_transport(const SerialPortSettings& settings) {
    return std::make_unique<SerialTransport>(settings);
}

} // namespace triaxcal::rig
