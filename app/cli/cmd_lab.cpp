// posicast-cli lab init|status|config, and the lab library in `posicast-cli sessions` (--server URL):
// publish, list, show, export, whatif.

#include "app/cli/cli_support.hpp"
#include "app/cli/lab_sessions.hpp"
#include "core/storage/lab_library.hpp"
#include "core/storage/lab_publisher.hpp"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>

#include <cmath>
#include <memory>

namespace posicast::cli {
namespace {

// The most sessions one page of `sessions list --server` holds.
constexpr int kMaxPage = 100000;

// The server of --server, else the lab settings (`lab config`); a UsageError when neither names one.
QString serverUrl(const QCommandLineParser& parser)
{
    if (parser.isSet(QStringLiteral("server")))
        return parser.value(QStringLiteral("server"));
    const storage::LabServerSettings settings = storage::labServerSettings();
    if (!settings.isSet())
        throw UsageError(tr("say which lab server: --server URL (e.g. postgresql://bench1@labserver/posicast), "
                            "or store one with 'posicast-cli lab config --host HOST'"));
    return QString::fromStdString(settings.url());
}

std::unique_ptr<storage::LabLibrary> connect(const QString& url)
{
    try {
        return std::make_unique<storage::LabLibrary>(url.toStdString());
    } catch (const storage::LabUnreachable& e) {
        throw RunError(tr("%1. Nothing was changed; run the command again when the server is reachable.")
                           .arg(QString::fromUtf8(e.what())));
    } catch (const storage::LabRefused& e) {
        throw RunError(tr("%1. Nothing was changed.").arg(QString::fromUtf8(e.what())));
    }
}

// The sslmodes libpq knows, and "" for the default (lab_connection.hpp).
QString checkedSslMode(const QString& mode)
{
    const QStringList modes{QStringLiteral("disable"), QStringLiteral("allow"), QStringLiteral("prefer"),
                            QStringLiteral("require"), QStringLiteral("verify-ca"), QStringLiteral("verify-full")};
    if (!mode.isEmpty() && !modes.contains(mode))
        throw UsageError(tr("--sslmode: '%1' is not one of %2 (or '' for the default)").arg(mode, modes.join(QStringLiteral(", "))));
    return mode;
}

QJsonValue jsonNumber(double v)
{
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue();
}

QJsonObject toJson(const storage::LabSession& l)
{
    const storage::SessionSummary& s = l.summary;
    QJsonArray tags;
    for (const std::string& t : s.tags)
        tags.append(QString::fromStdString(t));
    QJsonObject metrics;
    for (const auto& [name, value] : l.metrics)
        metrics.insert(QString::fromStdString(name), jsonNumber(value));
    QJsonObject o{{QStringLiteral("id"), static_cast<qint64>(s.id)},
                  {QStringLiteral("uid"), QString::fromStdString(l.uid)},
                  {QStringLiteral("bench"), QString::fromStdString(l.bench)},
                  {QStringLiteral("user"), QString::fromStdString(l.user)},
                  {QStringLiteral("ownBench"), l.ownBench},
                  {QStringLiteral("name"), QString::fromStdString(s.name)},
                  {QStringLiteral("started"), QString::fromStdString(s.startedUtc)},
                  {QStringLiteral("ended"), s.endedUtc ? QJsonValue(QString::fromStdString(*s.endedUtc)) : QJsonValue()},
                  {QStringLiteral("interrupted"), s.interrupted()},
                  {QStringLiteral("published"), QString::fromStdString(l.publishedUtc)},
                  {QStringLiteral("rig"), QString::fromStdString(s.rig)},
                  {QStringLiteral("method"), QString::fromStdString(l.method)},
                  {QStringLiteral("sampleRateHz"), s.sampleRateHz},
                  {QStringLiteral("frames"), static_cast<qint64>(s.frameCount)},
                  {QStringLiteral("durationS"), s.durationS()},
                  {QStringLiteral("notes"), QString::fromStdString(s.notes)},
                  {QStringLiteral("tags"), tags},
                  {QStringLiteral("metrics"), metrics}};
    if (s.endReason)
        o.insert(QStringLiteral("endReason"), QString::fromStdString(*s.endReason));
    return o;
}

qint64 idArgument(const QString& text)
{
    bool ok = false;
    const qint64 id = text.toLongLong(&ok);
    if (!ok || id <= 0)
        throw UsageError(tr("'%1' is not a session id").arg(text));
    return id;
}

int publish(const QCommandLineParser& parser, const QStringList& positional)
{
    const bool all = parser.isSet(QStringLiteral("all"));
    if (all == !positional.isEmpty())
        throw UsageError(tr("publish needs a session id or --all (not both)"));
    const std::string local = libraryPath(parser, QCommandLineOption(QStringLiteral("db")));
    storage::Publisher publisher;
    publisher.user = parser.isSet(QStringLiteral("user")) ? parser.value(QStringLiteral("user")).toStdString()
                                                           : storage::currentUserName();
    const auto lab = connect(serverUrl(parser));
    std::vector<std::int64_t> ids;
    if (all)
        ids = storage::unpublishedSessions(local, *lab);
    else
        ids.push_back(idArgument(positional.first()));
    const QString server = QString::fromStdString(lab->serverDescription());
    int lastTenth = -1;
    std::int64_t lastSession = 0;
    std::vector<storage::PublishResult> results;
    try {
        results = storage::publishSessions(local, *lab, ids, publisher,
                                           [&](std::int64_t id, std::int64_t done, std::int64_t total) {
            const int tenth = total > 0 ? static_cast<int>(10 * done / total) : 10;
            if (id != lastSession || tenth != lastTenth) {
                err() << tr("session %1: %2 of %3 frames").arg(id).arg(done).arg(total) << '\n';
                err().flush();
                lastSession = id;
                lastTenth = tenth;
            }
            return true;
        });
    } catch (const storage::LabUnreachable& e) {
        throw RunError(tr("%1. The sessions published before stay published; the rest is published by the "
                          "same command later.").arg(QString::fromUtf8(e.what())));
    }
    // A session that could not be published is named with why; the others went on. Exit status 1 then.
    int failed = 0;
    for (const auto& r : results)
        if (!r.error.empty()) {
            err() << tr("Session %1 was not published: %2").arg(r.localId).arg(QString::fromStdString(r.error)) << '\n';
            ++failed;
        }
    if (parser.isSet(QStringLiteral("json"))) {
        QJsonArray published, notPublished;
        for (const auto& r : results)
            if (r.error.empty())
                published.append(QJsonObject{{QStringLiteral("local"), static_cast<qint64>(r.localId)},
                                             {QStringLiteral("server"), static_cast<qint64>(r.outcome.serverId)},
                                             {QStringLiteral("alreadyThere"), r.outcome.alreadyThere},
                                             {QStringLiteral("byAnother"), r.outcome.byAnother},
                                             {QStringLiteral("frames"), static_cast<qint64>(r.outcome.frames)}});
            else
                notPublished.append(QJsonObject{{QStringLiteral("local"), static_cast<qint64>(r.localId)},
                                                {QStringLiteral("error"), QString::fromStdString(r.error)}});
        printJson({{QStringLiteral("server"), server}, {QStringLiteral("bench"), QString::fromStdString(lab->role())},
                   {QStringLiteral("published"), published}, {QStringLiteral("failed"), notPublished}});
        return failed ? 1 : 0;
    }
    if (results.empty())
        out() << tr("Every session is already published to %1").arg(server) << '\n';
    for (const auto& r : results)
        if (r.outcome.byAnother)
            out() << tr("Session %1 is being published to %2 by another publisher at this moment").arg(r.localId).arg(server) << '\n';
        else if (r.error.empty())
            out() << (r.outcome.alreadyThere ? tr("Session %1 was already on %3 as %2").arg(r.localId).arg(r.outcome.serverId).arg(server)
                                             : tr("Published session %1 as %2 on %3 (%4 frames)").arg(r.localId)
                                                   .arg(r.outcome.serverId).arg(server).arg(r.outcome.frames))
                  << '\n';
    return failed ? 1 : 0;
}

int list(const QCommandLineParser& parser)
{
    storage::LabQuery query = storage::labQuery(
        [&](const char* field) { return parser.value(QString::fromLatin1(field)).toStdString(); });
    if (parser.isSet(QStringLiteral("limit"))) {
        query.limit = parseInteger(QStringLiteral("--limit"), parser.value(QStringLiteral("limit")));
        if (query.limit < 1 || query.limit > kMaxPage)
            throw UsageError(tr("--limit: %1 is not in 1..%2").arg(query.limit).arg(kMaxPage));
    }
    if (parser.isSet(QStringLiteral("offset"))) {
        query.offset = parseInteger(QStringLiteral("--offset"), parser.value(QStringLiteral("offset")));
        if (query.offset < 0)
            throw UsageError(tr("--offset: %1 is below 0").arg(query.offset));
    }
    const auto lab = connect(serverUrl(parser));
    const auto sessions = lab->list(query);
    const std::int64_t total = lab->count(query);
    if (parser.isSet(QStringLiteral("json"))) {
        QJsonArray all;
        for (const auto& s : sessions)
            all.append(toJson(s));
        printJson({{QStringLiteral("server"), QString::fromStdString(lab->serverDescription())},
                   {QStringLiteral("total"), static_cast<qint64>(total)}, {QStringLiteral("offset"), static_cast<qint64>(query.offset)},
                   {QStringLiteral("limit"), query.limit}, {QStringLiteral("sessions"), all}});
        return 0;
    }
    // A page that is not all of the search says which one it is, and how to get the next.
    const auto shown = static_cast<std::int64_t>(sessions.size());
    if (shown < total)
        err() << (query.offset + shown < total
                      ? tr("Sessions %1 to %2 of %3; the next ones: --offset %4").arg(query.offset + 1).arg(query.offset + shown)
                            .arg(total).arg(query.offset + shown)
                      : tr("Sessions %1 to %2 of %3").arg(query.offset + 1).arg(query.offset + shown).arg(total))
              << '\n';
    if (sessions.empty())
        out() << tr("No sessions on %1").arg(QString::fromStdString(lab->serverDescription())) << '\n';
    for (const auto& l : sessions)
        out() << QStringLiteral("%1  %2  %3  %4  %5  %6  %7 s  %8")
                     .arg(l.summary.id, 4).arg(QString::fromStdString(l.summary.startedUtc), QString::fromStdString(l.bench),
                                              QString::fromStdString(l.user), QString::fromStdString(l.summary.rig),
                                              QString::fromStdString(l.method.empty() ? "-" : l.method))
                     .arg(l.summary.durationS(), 0, 'f', 1).arg(QString::fromStdString(l.summary.name))
              << '\n';
    return 0;
}

int show(const QCommandLineParser& parser, qint64 id)
{
    const auto lab = connect(serverUrl(parser));
    storage::LabSession l;
    try {
        l = lab->get(id);
    } catch (const storage::NoSuchSession& e) {
        throw UsageError(QString::fromUtf8(e.what()));
    }
    if (parser.isSet(QStringLiteral("json"))) {
        printJson(toJson(l));
        return 0;
    }
    const storage::SessionSummary& s = l.summary;
    out() << tr("Session %1: %2").arg(s.id).arg(QString::fromStdString(s.name)) << '\n'
          << tr("  bench %1, user %2%3").arg(QString::fromStdString(l.bench), QString::fromStdString(l.user),
                                             l.ownBench ? tr(" (this bench)") : QString()) << '\n'
          << tr("  started %1, published %2").arg(QString::fromStdString(s.startedUtc), QString::fromStdString(l.publishedUtc)) << '\n'
          << tr("  rig %1, shaper %2, %3 Hz, %4 frames, %5 s")
                 .arg(QString::fromStdString(s.rig), QString::fromStdString(l.method.empty() ? "-" : l.method))
                 .arg(s.sampleRateHz).arg(s.frameCount).arg(s.durationS(), 0, 'f', 3) << '\n';
    if (!s.tags.empty()) {
        QStringList tags;
        for (const auto& t : s.tags)
            tags << QString::fromStdString(t);
        out() << tr("  tags: %1").arg(tags.join(QStringLiteral(", "))) << '\n';
    }
    for (const auto& [name, value] : l.metrics)
        if (std::isfinite(value))
            out() << "  " << QString::fromStdString(name) << " = " << value << '\n';
    return 0;
}

// Removes option (and its value) from args; returns the value, or nothing if it was not there.
std::optional<QString> takeOption(QStringList& args, const QString& option)
{
    const qsizetype i = args.indexOf(option);
    if (i < 0)
        return std::nullopt;
    const QString value = args.value(i + 1);
    args.remove(i, std::min<qsizetype>(2, args.size() - i));
    return value;
}

// sessions export|whatif ID --server URL: the session copied into the cache, then the local command on it.
void redirectToCache(QStringList& args)
{
    if (args.contains(QStringLiteral("--db")))
        throw UsageError(tr("--db and --server exclude each other: the session is read from the server"));
    if (args.contains(QStringLiteral("--record")))
        throw UsageError(tr("--record with --server: record what-if runs into the local library (drop --server "
                            "after fetching) or leave out --record"));
    const QString url = takeOption(args, QStringLiteral("--server")).value_or(QString());
    if (url.trimmed().isEmpty())   // as parseArguments refuses any empty value
        throw UsageError(tr("--server: the value is empty"));
    const std::string cache = takeOption(args, QStringLiteral("--cache")).value_or(QString::fromStdString(storage::defaultLabCachePath())).toStdString();
    // The first positional argument after the action is the server's id (the local options that take a
    // value are those of cmd_sessions.cpp).
    const QStringList valueOptions{QStringLiteral("--format"), QStringLiteral("--out"), QStringLiteral("--shaper"),
                                   QStringLiteral("--modes"), QStringLiteral("--model")};
    qsizetype idIndex = -1;
    for (qsizetype i = 2; i < args.size() && idIndex < 0; ++i) {
        if (valueOptions.contains(args[i]))
            ++i;
        else if (!args[i].startsWith(QLatin1Char('-')))
            idIndex = i;
    }
    if (idIndex < 0)
        throw UsageError(tr("a session id is needed (see 'posicast-cli sessions list --server URL')"));
    const qint64 serverId = idArgument(args[idIndex]);
    checkpoint();
    const auto lab = connect(url);
    std::int64_t cachedId = 0;
    try {
        cachedId = lab->fetch(serverId, cache);
    } catch (const storage::NoSuchSession& e) {
        throw UsageError(QString::fromUtf8(e.what()));
    }
    args[idIndex] = QString::number(cachedId);
    args << QStringLiteral("--db") << QString::fromStdString(cache);
}

// lab cache status|clear: the local copies of server sessions (replay, compare, export, what if read them).
int labCache(const QString& what, const QString& file, bool json)
{
    if (what != QLatin1String("status") && what != QLatin1String("clear"))
        throw UsageError(what.isEmpty() ? tr("lab cache: say status or clear")
                                        : tr("lab cache: unknown action '%1' (status or clear)").arg(what));
    // The library and SQLite's journal files beside it.
    const QStringList files{file, file + QStringLiteral("-wal"), file + QStringLiteral("-shm")};
    qint64 bytes = 0;
    for (const QString& f : files)
        bytes += QFileInfo(f).size();
    const bool exists = QFileInfo::exists(file);
    const qint64 sessions = exists ? static_cast<qint64>(storage::SessionStore(file.toStdString()).list().size()) : 0;
    const QString megabytes = QString::number(static_cast<double>(bytes) / (1024.0 * 1024.0), 'f', 1);
    if (what == QLatin1String("clear")) {
        for (const QString& f : files)
            if (QFileInfo::exists(f) && !QFile::remove(f))
                throw RunError(tr("cannot remove '%1'").arg(f));
    }
    if (json) {
        printJson({{QStringLiteral("cache"), file}, {QStringLiteral("sessions"), sessions}, {QStringLiteral("bytes"), bytes},
                   {QStringLiteral("cleared"), what == QLatin1String("clear")}});
        return 0;
    }
    if (!exists)
        out() << tr("There is no lab cache at %1").arg(file) << '\n';
    else if (what == QLatin1String("clear"))
        out() << tr("Removed the lab cache %1 (%2 sessions, %3 MB); sessions are fetched again when opened").arg(file).arg(sessions).arg(megabytes) << '\n';
    else
        out() << tr("The lab cache %1 holds %2 sessions, %3 MB").arg(file).arg(sessions).arg(megabytes) << '\n';
    return 0;
}

} // namespace

int runLab(const QStringList& args)
{
    const QString action = args.value(1);
    QCommandLineParser parser;
    const QCommandLineOption server(QStringLiteral("server"), tr("The lab server: a PostgreSQL URL or connection string."), tr("URL"));
    const QCommandLineOption host(QStringLiteral("host"), tr("config: the server's host name or socket folder."), tr("HOST"));
    const QCommandLineOption port(QStringLiteral("port"), tr("config: the server's port."), tr("PORT"));
    const QCommandLineOption database(QStringLiteral("database"), tr("config: the database."), tr("NAME"));
    const QCommandLineOption user(QStringLiteral("user"), tr("config: this bench's database role."), tr("ROLE"));
    const QCommandLineOption sslmode(QStringLiteral("sslmode"),
                                     tr("config: the TLS asked of the server (libpq's sslmode; '' for the default: "
                                        "PGSSLMODE, else verify-full for a server on the network)."), tr("MODE"));
    const QCommandLineOption sslrootcert(QStringLiteral("sslrootcert"),
                                         tr("config: the certificate of the CA that signed the server's ('' for "
                                            "libpq's default, ~/.postgresql/root.crt)."), tr("FILE"));
    const QCommandLineOption cache(QStringLiteral("cache"), tr("cache: the lab cache (default: the one the workbench and the CLI use)."), tr("FILE"));
    const QCommandLineOption json(QStringLiteral("json"), tr("Print the result as JSON."));
    for (const auto& o : {server, host, port, database, user, sslmode, sslrootcert, cache, json})
        parser.addOption(o);
    QStringList optionArgs = args;
    if (!action.startsWith(QLatin1Char('-')) && !action.isEmpty())
        optionArgs.removeAt(1);
    QString cacheAction;
    if (action == QLatin1String("cache") && optionArgs.size() > 1 && !optionArgs[1].startsWith(QLatin1Char('-')))
        cacheAction = optionArgs.takeAt(1);
    if (!parseArguments(parser, optionArgs,
                        tr("The lab library on a PostgreSQL server.\n"
                           "  lab init --server URL     create or migrate the schema (as the server's administrator)\n"
                           "  lab status [--server URL] the server, this bench's role, TLS, the sessions per bench\n"
                           "  lab config [--host HOST --port PORT --database NAME --user ROLE --sslmode MODE --sslrootcert FILE]\n"
                           "                            the stored connection\n"
                           "  lab cache status|clear [--cache FILE]  the local copies of server sessions\n"
                           "Passwords come from ~/.pgpass or PGPASSWORD; Posicast never stores them.")))
        return 0;
    if (action == QLatin1String("config")) {
        storage::LabServerSettings s = storage::labServerSettings();
        if (parser.isSet(host))
            s.host = parser.value(host).toStdString();
        if (parser.isSet(port))
            s.port = parseInteger(QStringLiteral("--port"), parser.value(port), control::Range{1, 65535, ""});
        if (parser.isSet(database))
            s.database = parser.value(database).toStdString();
        if (parser.isSet(user))
            s.user = parser.value(user).toStdString();
        if (parser.isSet(sslmode))
            s.sslmode = checkedSslMode(parser.value(sslmode)).toStdString();
        if (parser.isSet(sslrootcert)) {
            const QString file = parser.value(sslrootcert);
            const QFileInfo info(file);
            if (!file.isEmpty() && !(info.isFile() && info.isReadable()))
                throw UsageError(tr("--sslrootcert: cannot read the file '%1'").arg(file));
            s.sslrootcert = file.isEmpty() ? std::string() : info.absoluteFilePath().toStdString();
        }
        if (s.port < 1 || s.port > 65535)
            throw UsageError(tr("--port: %1 is not in 1..65535").arg(s.port));
        checkpoint();
        if (parser.isSet(host) || parser.isSet(port) || parser.isSet(database) || parser.isSet(user) || parser.isSet(sslmode)
            || parser.isSet(sslrootcert))
            storage::setLabServerSettings(s);
        if (parser.isSet(json))
            printJson({{QStringLiteral("host"), QString::fromStdString(s.host)}, {QStringLiteral("port"), s.port},
                       {QStringLiteral("database"), QString::fromStdString(s.database)},
                       {QStringLiteral("user"), QString::fromStdString(s.user)},
                       {QStringLiteral("sslmode"), QString::fromStdString(s.sslmode)},
                       {QStringLiteral("sslrootcert"), QString::fromStdString(s.sslrootcert)}});
        else
            out() << (s.isSet() ? QString::fromStdString(s.url()) : tr("No lab server is set")) << '\n';
        return 0;
    }
    if (action == QLatin1String("cache"))
        return labCache(cacheAction, parser.isSet(cache) ? parser.value(cache) : QString::fromStdString(storage::defaultLabCachePath()),
                        parser.isSet(json));
    if (action != QLatin1String("init") && action != QLatin1String("status"))
        throw UsageError(action.isEmpty() ? tr("say what to do: init, status, config or cache")
                                          : tr("unknown action '%1' (init, status, config or cache)").arg(action));
    const QString url = serverUrl(parser);
    checkpoint();
    const auto lab = connect(url);
    const QString description = QString::fromStdString(lab->serverDescription());
    if (action == QLatin1String("init")) {
        const int before = lab->initialise();
        if (parser.isSet(json))
            printJson({{QStringLiteral("server"), description}, {QStringLiteral("schemaBefore"), before},
                       {QStringLiteral("schema"), storage::LabLibrary::kSchemaVersion}});
        else if (before == storage::LabLibrary::kSchemaVersion)
            out() << tr("The lab library on %1 is up to date (schema %2)").arg(description).arg(before) << '\n';
        else
            out() << tr("The lab library on %1 is at schema %2 (was %3). Add a role per bench: see docs/lab-library.md")
                         .arg(description).arg(storage::LabLibrary::kSchemaVersion).arg(before)
                  << '\n';
        return 0;
    }
    lab->requireSchema();
    const storage::LabSslMode tls = storage::labSslMode(url.toStdString());
    const auto perBench = lab->sessionsPerBench();
    if (parser.isSet(json)) {
        QJsonObject benches;
        for (const auto& [bench, count] : perBench)
            benches.insert(QString::fromStdString(bench), static_cast<qint64>(count));
        printJson({{QStringLiteral("server"), description}, {QStringLiteral("schema"), lab->schemaVersion()},
                   {QStringLiteral("bench"), QString::fromStdString(lab->role())},
                   {QStringLiteral("tls"), lab->encrypted()}, {QStringLiteral("sslmode"), QString::fromStdString(tls.mode)},
                   {QStringLiteral("sslmodeFrom"), QString::fromStdString(tls.source)}, {QStringLiteral("benches"), benches}});
        return 0;
    }
    out() << tr("%1: schema %2, this bench publishes as '%3' (the role it logged in as), %4 (sslmode=%5: %6)")
                 .arg(description).arg(lab->schemaVersion())
                 .arg(QString::fromStdString(lab->role()), lab->encrypted() ? tr("TLS") : tr("not encrypted"),
                      QString::fromStdString(tls.mode), QString::fromStdString(tls.source))
          << '\n';
    for (const auto& [bench, count] : perBench)
        out() << tr("  %1: %2 sessions").arg(QString::fromStdString(bench)).arg(count) << '\n';
    return 0;
}

std::optional<int> runLabSessions(QStringList& args)
{
    const QString action = args.value(1);
    const bool toServer = args.contains(QStringLiteral("--server"));
    if ((action != QLatin1String("publish") && !toServer) || action.isEmpty() || action.startsWith(QLatin1Char('-')))
        return std::nullopt;   // no action: the local sessions say what to do (or print their help)
    if (action == QLatin1String("export") || action == QLatin1String("whatif")) {
        redirectToCache(args);
        return std::nullopt;
    }
    if (action == QLatin1String("delete"))
        throw UsageError(tr("sessions on the lab server are not deleted from Posicast; delete the local one without --server"));

    QCommandLineParser parser;
    const QCommandLineOption server(QStringLiteral("server"), tr("The lab server: a PostgreSQL URL or connection string."), tr("URL"));
    const QCommandLineOption db(QStringLiteral("db"), tr("publish: the local library (default: the setting, else the application-data folder)."), tr("FILE"));
    const QCommandLineOption all(QStringLiteral("all"), tr("publish: every session not yet on the server."));
    const QCommandLineOption user(QStringLiteral("user"), tr("publish: who recorded (default: the login name); list: only this user's."), tr("NAME"));
    const QCommandLineOption json(QStringLiteral("json"), tr("Print the result as JSON."));
    const QCommandLineOption search(QStringLiteral("search"), tr("list: name, notes or a tag contain TEXT."), tr("TEXT"));
    const QCommandLineOption rig(QStringLiteral("rig"), tr("list: only this rig's sessions."), tr("RIG"));
    const QCommandLineOption bench(QStringLiteral("bench"), tr("list: only this bench's sessions."), tr("BENCH"));
    const QCommandLineOption tag(QStringLiteral("tag"), tr("list: only sessions with this tag."), tr("TAG"));
    const QCommandLineOption method(QStringLiteral("method"), tr("list: only sessions recorded with this shaper."), tr("METHOD"));
    const QCommandLineOption since(QStringLiteral("since"), tr("list: started at or after (ISO 8601 date or time, UTC)."), tr("DATE"));
    const QCommandLineOption until(QStringLiteral("until"), tr("list: started before (ISO 8601 date or time, UTC)."), tr("DATE"));
    const QCommandLineOption limit(QStringLiteral("limit"), tr("list: at most N sessions, newest first (default 1000)."), tr("N"));
    const QCommandLineOption offset(QStringLiteral("offset"), tr("list: skip the first N sessions (the next page)."), tr("N"));
    const QString help = tr("Sessions on the lab server.\n"
                            "  sessions publish ID|--all [--server URL] [--db FILE] [--user NAME]\n"
                            "  sessions list --server URL [--bench B] [--user U] [--rig R] [--tag T] [--method M] [--since DATE] [--until DATE]\n"
                            "                [--limit N] [--offset N]\n"
                            "  sessions show ID --server URL\n"
                            "  sessions export|whatif ID --server URL ... (as for local sessions)");
    const std::optional<QStringList> parsed = parseActionArguments(parser, args, 2, {server, db, all, user, json, search, rig, bench, tag, method, since, until, limit, offset}, help);
    if (!parsed)
        return 0;
    const QStringList& positional = *parsed;
    if (positional.size() > 1 || (action == QLatin1String("list") && !positional.isEmpty()))
        throw UsageError(tr("unexpected argument '%1'").arg(positional.last()));
    if (action != QLatin1String("publish") && action != QLatin1String("list") && action != QLatin1String("show"))
        throw UsageError(tr("unknown action '%1' (publish, list, show, export or whatif with --server)").arg(action));
    if (action == QLatin1String("show") && positional.isEmpty())
        throw UsageError(tr("a session id is needed (see 'posicast-cli sessions list --server URL')"));
    checkpoint();
    if (action == QLatin1String("publish"))
        return publish(parser, positional);
    if (action == QLatin1String("list"))
        return list(parser);
    return show(parser, idArgument(positional.first()));
}

} // namespace posicast::cli
