#pragma once
// A throwaway PostgreSQL cluster for tests and benchmarks: initdb and pg_ctl of Debian's postgresql
// package in a temporary folder, listening only on a Unix socket in that folder (listen_addresses=''),
// password logins (scram-sha-256) read from a .pgpass file the process points PGPASSFILE at, and an empty
// database "posicast"; on request also on 127.0.0.1 (listenOnLoopback). PostgreSQL
// refuses to run as root, so as root the server runs as the package's 'postgres' account.

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>

#include <libpq-fe.h>
#include <pwd.h>
#include <sys/stat.h>
#include <unistd.h>

#include <string>

namespace posicast::test {

class PostgresCluster {
public:
    // POSICAST_PG_BIN, else Debian 12's PostgreSQL 15.
    static QString binDir()
    {
        const QString configured = qEnvironmentVariable("POSICAST_PG_BIN");
        return configured.isEmpty() ? QStringLiteral("/usr/lib/postgresql/15/bin") : configured;
    }
    static bool available()
    {
        return QFileInfo(binDir() + QStringLiteral("/initdb")).isExecutable()
               && QFileInfo(binDir() + QStringLiteral("/pg_ctl")).isExecutable();
    }
    static QString missingMessage()
    {
        return QStringLiteral("PostgreSQL server binaries not found in %1 (initdb, pg_ctl): install Debian's "
                              "'postgresql' with scripts/install-deps.sh").arg(binDir());
    }

    PostgresCluster() = default;
    ~PostgresCluster() { stop(); }
    PostgresCluster(const PostgresCluster&) = delete;
    PostgresCluster& operator=(const PostgresCluster&) = delete;

    // initdb (superuser 'admin') and start; error says what failed. fsync off unless durable.
    bool start(QString* error, bool durable = false)
    {
        m_durable = durable;
        if (!m_dir.isValid())
            return fail(error, QStringLiteral("no temporary folder"));
        if (geteuid() == 0) {
            const passwd* account = getpwnam("postgres");
            if (!account)
                return fail(error, QStringLiteral("running as root needs the account 'postgres' (made by Debian's postgresql package)"));
            m_runAs = QStringLiteral("postgres");
            if (chown(QFile::encodeName(m_dir.path()).constData(), account->pw_uid, account->pw_gid) != 0)
                return fail(error, QStringLiteral("cannot give %1 to postgres").arg(m_dir.path()));
        }
        const QString pwFile = m_dir.filePath(QStringLiteral("admin.pw"));
        if (!writeFile(pwFile, QByteArrayLiteral("admin-secret\n")))
            return fail(error, QStringLiteral("cannot write %1").arg(pwFile));
        if (!m_runAs.isEmpty()) {
            const passwd* account = getpwnam("postgres");
            if (chown(QFile::encodeName(pwFile).constData(), account->pw_uid, account->pw_gid) != 0)
                return fail(error, QStringLiteral("cannot give %1 to postgres").arg(pwFile));
        }
        QString output;
        if (!runAsServer(QStringLiteral("initdb"), {QStringLiteral("-D"), dataDir(), QStringLiteral("-U"), QStringLiteral("admin"),
                                                    QStringLiteral("--auth=scram-sha-256"), QStringLiteral("--pwfile=") + pwFile,
                                                    QStringLiteral("-E"), QStringLiteral("UTF8"), QStringLiteral("--no-instructions")},
                         &output))
            return fail(error, QStringLiteral("initdb failed: ") + output);
        QFile::remove(pwFile);
        addLogin(QStringLiteral("admin"), QStringLiteral("admin-secret"));
        if (!resume(error))
            return false;
        return exec("CREATE DATABASE posicast", error, QStringLiteral("postgres"));
    }

    // Runs sql as the superuser 'admin'; false with the server's message in error.
    bool exec(const std::string& sql, QString* error = nullptr, const QString& database = QStringLiteral("posicast")) const
    {
        PGconn* conn = PQconnectdb(url(QStringLiteral("admin"), database).c_str());
        PGresult* r = PQstatus(conn) == CONNECTION_OK ? PQexec(conn, sql.c_str()) : nullptr;
        const bool ok = r && PQresultStatus(r) == PGRES_COMMAND_OK;
        if (!ok && error)
            *error = QString::fromUtf8(PQerrorMessage(conn));
        PQclear(r);
        PQfinish(conn);
        return ok;
    }

    // A login role for a bench, in the group posicast_bench (made by 'posicast-cli lab init'), with its password
    // in the .pgpass file.
    bool addBench(const QString& role, QString* error = nullptr)
    {
        const QString password = role + QStringLiteral("-pw");
        addLogin(role, password);
        return exec(QStringLiteral("CREATE ROLE %1 LOGIN PASSWORD '%2' IN ROLE posicast_bench").arg(role, password).toStdString(), error);
    }

    // Before start(): listen on 127.0.0.1:port as well (only the loopback address, never another), with
    // these further server options (e.g. "-c ssl=on -c ssl_cert_file=..."). url() then names the port too.
    void listenOnLoopback(int port, const QString& options = {})
    {
        m_port = port;
        m_loopbackOptions = options;
    }

    // Starts the server again after stop().
    bool resume(QString* error)
    {
        QString options = QStringLiteral("-c listen_addresses='' -k %1 -c max_connections=40").arg(m_dir.path());
        if (m_port != 0)
            options += QStringLiteral(" -p %1 -c listen_addresses=127.0.0.1 %2").arg(m_port).arg(m_loopbackOptions);
        if (!m_durable)
            options += QStringLiteral(" -c fsync=off -c synchronous_commit=off -c full_page_writes=off");
        QString output;
        if (!runAsServer(QStringLiteral("pg_ctl"), {QStringLiteral("-D"), dataDir(), QStringLiteral("-o"), options,
                                                    QStringLiteral("-l"), m_dir.filePath(QStringLiteral("server.log")),
                                                    QStringLiteral("-w"), QStringLiteral("-t"), QStringLiteral("60"),
                                                    QStringLiteral("start")},
                         &output))
            return fail(error, QStringLiteral("pg_ctl start failed: ") + output + serverLog());
        m_running = true;
        return true;
    }

    void stop()
    {
        if (!m_running)
            return;
        runAsServer(QStringLiteral("pg_ctl"), {QStringLiteral("-D"), dataDir(), QStringLiteral("-m"), QStringLiteral("fast"),
                                               QStringLiteral("-w"), QStringLiteral("stop")},
                    nullptr);
        m_running = false;
    }

    // A libpq connection string for role on database.
    std::string url(const QString& role, const QString& database = QStringLiteral("posicast")) const
    {
        return QStringLiteral("host=%1 dbname=%2 user=%3").arg(m_dir.path(), database, role).toStdString()
               + (m_port != 0 ? " port=" + std::to_string(m_port) : std::string());
    }

    // Adds role's password to the .pgpass file and points PGPASSFILE at it (for this process and children).
    void addLogin(const QString& role, const QString& password)
    {
        QFile file(passFile());
        if (file.open(QIODevice::Append)) {
            file.write(QStringLiteral("*:*:*:%1:%2\n").arg(role, password).toUtf8());
            file.close();
        }
        chmod(QFile::encodeName(passFile()).constData(), 0600);
        qputenv("PGPASSFILE", QFile::encodeName(passFile()));
    }

    QString passFile() const { return m_dir.filePath(QStringLiteral("pgpass")); }
    QString folder() const { return m_dir.path(); }
    QString serverLog() const
    {
        QFile log(m_dir.filePath(QStringLiteral("server.log")));
        return log.open(QIODevice::ReadOnly) ? QString::fromUtf8(log.readAll().right(2000)) : QString();
    }

private:
    QString dataDir() const { return m_dir.filePath(QStringLiteral("data")); }

    static bool fail(QString* error, const QString& message)
    {
        if (error)
            *error = message;
        return false;
    }

    static bool writeFile(const QString& path, const QByteArray& bytes)
    {
        QFile file(path);
        return file.open(QIODevice::WriteOnly | QIODevice::Truncate) && file.write(bytes) == bytes.size();
    }

    bool runAsServer(const QString& tool, const QStringList& args, QString* output) const
    {
        QProcess p;
        p.setProcessChannelMode(QProcess::MergedChannels);
        const QString program = binDir() + QLatin1Char('/') + tool;
        if (m_runAs.isEmpty())
            p.start(program, args);
        else
            p.start(QStringLiteral("runuser"), QStringList{QStringLiteral("-u"), m_runAs, QStringLiteral("--"), program} + args);
        const bool done = p.waitForFinished(120000);
        if (output)
            *output = QString::fromUtf8(p.readAll());
        return done && p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
    }

    QTemporaryDir m_dir{QDir::tempPath() + QStringLiteral("/posicast-pg-XXXXXX")};
    QString m_runAs;
    int m_port = 0;
    QString m_loopbackOptions;
    bool m_running = false;
    bool m_durable = false;
};

} // namespace posicast::test

// In a QtTest's initTestCase(): skips the test where PostgreSQL's server is not installed, else starts
// cluster, failing the test with what went wrong when it cannot.
#define POSICAST_START_POSTGRES(cluster)                                                         \
    do {                                                                                         \
        if (!posicast::test::PostgresCluster::available())                                       \
            QSKIP(qPrintable(posicast::test::PostgresCluster::missingMessage()));                \
        QString startError;                                                                      \
        QVERIFY2((cluster).start(&startError), qPrintable(startError));                          \
    } while (false)
