#include "core/storage/export.hpp"

#include "core/storage/atomic_file.hpp"
#include "core/control/number_text.hpp"

#include <QDateTime>
#include <QString>

#include <algorithm>
#include <array>
#include <charconv>
#include <cstring>
#include <limits>
#include <set>
#include <stdexcept>

namespace posicast::storage {

namespace {
// Frames are read this many ticks at a time, so a long session never sits in memory whole.
constexpr std::int64_t kWindowTicks = 1 << 16;

void appendNumber(std::string& line, double v)
{
    std::array<char, 32> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v, std::chars_format::general, 17);
    line.append(buffer.data(), result.ptr);
}

// Calls visit(from, to) on the session's ticks window by window, from the first to the last; visit says
// whether its window held samples. An empty window (a gap, or a damaged summary whose tick range is far
// longer than its chunks) resumes at the next chunk instead of walking empty windows one by one.
template <class Visit>
void forEachWindow(const SessionReader& session, Visit&& visit)
{
    for (std::int64_t from = session.firstTick(); from < session.endTick();) {
        const std::int64_t to = std::min(from + kWindowTicks, session.endTick());
        from = visit(from, to) ? to : session.nextChunkTick(0, to);
    }
}

// The samples of every signal over one window, checked to lie on the same ticks.
std::vector<Series> window(const SessionReader& session, std::int64_t from, std::int64_t to)
{
    std::vector<Series> all;
    for (std::size_t s = 0; s < session.signalList().size(); ++s) {
        all.push_back(session.samples(static_cast<int>(s), from, to));
        if (all.back().ticks != all.front().ticks)
            throw DatabaseError("session " + control::numberText(session.summary().id) + ": signal '"
                                + session.signalList()[s].name + "' is not on the same ticks as '"
                                + session.signalList()[0].name + "' between ticks " + control::numberText(from)
                                + " and " + control::numberText(to) + " (damaged)");
    }
    return all;
}

// --- MAT level 5 ---------------------------------------------------------------------------------
enum : std::uint32_t { miINT8 = 1, miUINT16 = 4, miINT32 = 5, miUINT32 = 6, miDOUBLE = 9, miMATRIX = 14 };
enum : std::uint32_t { mxCHAR_CLASS = 4, mxDOUBLE_CLASS = 6 };

std::uint32_t padded(std::uint64_t bytes)
{
    return static_cast<std::uint32_t>((bytes + 7) / 8 * 8);
}

class MatWriter {
public:
    MatWriter(const std::string& path, std::ostream& out) : m_path(path), m_out(out)
    {
        std::string text = "MATLAB 5.0 MAT-file, Platform: posicast, Created on: "
                           + QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
        text.resize(116, ' ');
        m_out.write(text.data(), 116);
        const std::array<char, 8> subsystem{};
        m_out.write(subsystem.data(), 8);
        u16(0x0100);
        m_out.write("IM", 2); // read as a little-endian uint16 this is 'MI': the file is little-endian
    }

    // Starts a rows x cols variable of the given class whose data element has dataBytes of dataType.
    void begin(const std::string& name, std::uint32_t arrayClass, std::uint32_t rows, std::uint32_t cols,
               std::uint32_t dataType, std::uint64_t dataBytes)
    {
        const std::uint64_t total = 16 + 16 + 8 + padded(name.size()) + 8 + padded(dataBytes);
        if (total > std::numeric_limits<std::uint32_t>::max())
            throw std::runtime_error("'" + m_path + "': variable '" + name + "' is too large for a level-5 MAT-file");
        u32(miMATRIX);
        u32(static_cast<std::uint32_t>(total));
        u32(miUINT32), u32(8), u32(arrayClass), u32(0);          // array flags
        u32(miINT32), u32(8), u32(rows), u32(cols);              // dimensions
        u32(miINT8), u32(static_cast<std::uint32_t>(name.size())); // name
        m_out.write(name.data(), static_cast<std::streamsize>(name.size()));
        pad(name.size());
        u32(dataType);
        u32(static_cast<std::uint32_t>(dataBytes));
        m_pending = dataBytes;
    }
    void doubles(const std::vector<double>& values)
    {
        for (const double v : values) {
            std::uint64_t bits = 0;
            std::memcpy(&bits, &v, 8);
            for (int b = 0; b < 8; ++b)
                m_out.put(static_cast<char>((bits >> (8 * b)) & 0xffu));
        }
    }
    void end() { pad(m_pending); }

    void column(const std::string& name, const std::vector<double>& values)
    {
        begin(name, mxDOUBLE_CLASS, static_cast<std::uint32_t>(values.size()), 1, miDOUBLE, 8 * values.size());
        doubles(values);
        end();
    }
    void chars(const std::string& name, const std::string& utf8)
    {
        const std::u16string text = QString::fromStdString(utf8).toStdU16String();
        begin(name, mxCHAR_CLASS, text.empty() ? 0 : 1, static_cast<std::uint32_t>(text.size()), miUINT16,
              2 * text.size());
        for (const char16_t c : text)
            u16(static_cast<std::uint16_t>(c));
        end();
    }
private:
    void u16(std::uint16_t v)
    {
        m_out.put(static_cast<char>(v & 0xffu));
        m_out.put(static_cast<char>(v >> 8));
    }
    void u32(std::uint32_t v)
    {
        for (int b = 0; b < 4; ++b)
            m_out.put(static_cast<char>((v >> (8 * b)) & 0xffu));
    }
    void pad(std::uint64_t bytes)
    {
        for (std::uint64_t i = bytes; i % 8 != 0; ++i)
            m_out.put('\0');
    }

    std::string m_path;
    std::ostream& m_out;
    std::uint64_t m_pending = 0;
};
} // namespace

std::string matlabName(const std::string& name)
{
    std::string out;
    for (const char c : name)
        out += (std::isalnum(static_cast<unsigned char>(c)) != 0 && static_cast<unsigned char>(c) < 128) ? c : '_';
    if (out.empty() || std::isalpha(static_cast<unsigned char>(out.front())) == 0)
        out.insert(0, "s_");
    if (out.size() > 63)
        out.resize(63);
    return out;
}

void exportCsv(const SessionReader& session, std::ostream& out)
{
    std::string line = "tick,t [s]";
    for (const SignalInfo& s : session.signalList())
        line += "," + s.name + " [" + s.unit + "]";
    out << line << '\n';
    const double rate = session.summary().sampleRateHz;
    std::int64_t rows = 0;
    forEachWindow(session, [&](std::int64_t from, std::int64_t to) {
        const std::vector<Series> all = window(session, from, to);
        rows += static_cast<std::int64_t>(all.front().ticks.size());
        for (std::size_t row = 0; row < all.front().ticks.size(); ++row) {
            line = control::numberText(all.front().ticks[row]);
            line += ',';
            appendNumber(line, static_cast<double>(all.front().ticks[row]) / rate);
            for (const Series& s : all) {
                line += ',';
                appendNumber(line, s.values[row]);
            }
            out << line << '\n';
        }
        return !all.front().ticks.empty();
    });
    if (rows != session.summary().frameCount)
        throw DatabaseError("session " + control::numberText(session.summary().id) + " holds "
                            + control::numberText(rows) + " frames, its summary says "
                            + control::numberText(session.summary().frameCount) + " (damaged)");
}

void exportMat(const SessionReader& session, const std::string& path)
{
    const double rate = session.summary().sampleRateHz;
    const auto rows = static_cast<std::uint64_t>(session.summary().frameCount);
    if (rows > std::numeric_limits<std::uint32_t>::max() / 8)
        throw std::runtime_error("session " + control::numberText(session.summary().id)
                                 + " is too long for a level-5 MAT-file");
    AtomicFile file(path);
    MatWriter mat(path, file.stream());
    std::set<std::string> used{"tick", "t", "sample_rate_hz", "units", "event_tick", "event_text"};

    // Column c: -2 the ticks, -1 the time, else signal c; streamed window by window.
    const auto writeColumn = [&](const std::string& name, int c) {
        mat.begin(name, mxDOUBLE_CLASS, static_cast<std::uint32_t>(rows), 1, miDOUBLE, 8 * rows);
        std::uint64_t written = 0;
        forEachWindow(session, [&](std::int64_t from, std::int64_t to) {
            Series s = session.samples(c < 0 ? 0 : c, from, to);
            if (c < 0)
                std::transform(s.ticks.begin(), s.ticks.end(), s.values.begin(), [&](std::int64_t t) {
                    return c == -2 ? static_cast<double>(t) : static_cast<double>(t) / rate;
                });
            mat.doubles(s.values);
            written += s.values.size();
            return !s.values.empty();
        });
        if (written != rows)
            throw DatabaseError("session " + control::numberText(session.summary().id) + ": " + name + " has "
                                + control::numberText(written) + " samples, the session " + control::numberText(rows)
                                + " frames (damaged)");
        mat.end();
    };
    writeColumn("tick", -2);
    writeColumn("t", -1);
    std::string units;
    for (std::size_t c = 0; c < session.signalList().size(); ++c) {
        const SignalInfo& s = session.signalList()[c];
        std::string name = matlabName(s.name);
        for (int k = 2; used.count(name) != 0; ++k)
            name = matlabName(s.name).substr(0, 60) + "_" + control::numberText(k);
        used.insert(name);
        writeColumn(name, static_cast<int>(c));
        if (!units.empty())
            units += ", ";
        units += name + " [" + s.unit + "]";
    }
    mat.column("sample_rate_hz", {rate});
    mat.chars("units", units);
    std::vector<double> eventTicks;
    std::string eventText;
    for (const Event& e : session.events()) {
        eventTicks.push_back(static_cast<double>(e.tick));
        if (!eventText.empty())
            eventText += '\n';
        eventText += control::numberText(e.tick) + ' ' + e.kind + ' ' + e.payloadJson;
    }
    mat.column("event_tick", eventTicks);
    mat.chars("event_text", eventText);
    file.commit();
}

void exportCsv(const SessionReader& session, const std::string& path)
{
    AtomicFile file(path);
    exportCsv(session, file.stream());
    file.commit();
}

} // namespace posicast::storage
