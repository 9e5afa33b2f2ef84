// Connecting to the lab server over TCP, only ever on the loopback address: the sslmode chosen (the
// connection string's, PGSSLMODE, `lab config --sslmode`, else verify-full for a server on the network),
// a fake server that refuses TLS and asks for a clear-text password receiving none where TLS is required,
// a real cluster with a throwaway certificate made here (openssl) checked as verify-full asks, and
// passwords kept out of the messages.
#include "core/storage/lab_connection.hpp"
#include "core/storage/lab_library.hpp"
#include "tests/common/postgres_cluster.hpp"
#include "tests/common/processes.hpp"

#include <QTest>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>

#include <atomic>
#include <cstring>
#include <map>
#include <mutex>
#include <thread>

using namespace posicast;
using namespace posicast::storage;

namespace {

// A server on 127.0.0.1 that speaks just enough of PostgreSQL's protocol (version 3) to be given a
// password: it refuses TLS and GSS encryption ('N'), answers the startup message with
// AuthenticationCleartextPassword and records every PasswordMessage, then refuses the login.
class FakeServer {
public:
    FakeServer()
    {
        m_listen = socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in address{};
        address.sin_family = AF_INET;
        address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        socklen_t length = sizeof address;
        if (bind(m_listen, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || listen(m_listen, 8) != 0
            || getsockname(m_listen, reinterpret_cast<sockaddr*>(&address), &length) != 0)
            return;
        m_port = ntohs(address.sin_port);
        m_thread = std::thread([this] { serve(); });
    }
    ~FakeServer()
    {
        m_stop = true;
        if (m_thread.joinable())
            m_thread.join();
        close(m_listen);
    }
    int port() const { return m_port; }
    int connections() const { return m_connections.load(); }
    std::vector<std::string> passwords() const
    {
        const std::lock_guard lock(m_mutex);
        return m_passwords;
    }

private:
    static bool readAll(int fd, char* to, std::size_t n)
    {
        while (n > 0) {
            const ssize_t got = recv(fd, to, n, 0);
            if (got <= 0)
                return false;
            to += got;
            n -= static_cast<std::size_t>(got);
        }
        return true;
    }
    static std::uint32_t be32(const char* p)
    {
        std::uint32_t v;
        std::memcpy(&v, p, 4);
        return ntohl(v);
    }
    static void sendAll(int fd, const std::string& bytes) { (void)send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL); }
    static std::string int32(std::uint32_t v)
    {
        v = htonl(v);
        return std::string(reinterpret_cast<const char*>(&v), 4);
    }
    // A typed message: its type, its length (counting itself), its body.
    static std::string message(char type, const std::string& body)
    {
        std::string m(1, type);
        m += int32(static_cast<std::uint32_t>(4 + body.size()));
        m += body;
        return m;
    }

    void serve()
    {
        while (!m_stop) {
            pollfd p{m_listen, POLLIN, 0};
            if (poll(&p, 1, 100) <= 0)
                continue;
            const int fd = accept(m_listen, nullptr, nullptr);
            if (fd < 0)
                continue;
            ++m_connections;
            timeval timeout{5, 0};
            setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
            talk(fd);
            close(fd);
        }
    }

    void talk(int fd)
    {
        for (;;) {   // untyped messages: SSLRequest, GSSENCRequest, StartupMessage
            char header[4];
            if (!readAll(fd, header, 4))
                return;
            const std::uint32_t length = be32(header);
            if (length < 8 || length > 10000)
                return;
            std::string body(length - 4, '\0');
            if (!readAll(fd, body.data(), body.size()))
                return;
            const std::uint32_t code = be32(body.data());
            if (code == 80877103 || code == 80877104) {   // SSLRequest, GSSENCRequest
                sendAll(fd, "N");
                continue;
            }
            if (code != 196608)   // protocol 3.0
                return;
            break;
        }
        sendAll(fd, message('R', int32(3)));   // AuthenticationCleartextPassword
        char type = 0;
        char header[4];
        if (!readAll(fd, &type, 1) || type != 'p' || !readAll(fd, header, 4) || be32(header) < 5 || be32(header) > 10000)
            return;
        std::string password(be32(header) - 4, '\0');
        if (!readAll(fd, password.data(), password.size()))
            return;
        {
            const std::lock_guard lock(m_mutex);
            m_passwords.push_back(password.substr(0, password.find('\0')));
        }
        const std::string fields = std::string("SFATAL") + '\0' + "C28P01" + '\0'
                                   + "Mpassword authentication failed for user \"bench1\"" + '\0' + '\0';
        sendAll(fd, message('E', fields));
    }

    int m_listen = -1;
    int m_port = 0;
    std::atomic<bool> m_stop{false};
    std::atomic<int> m_connections{0};
    mutable std::mutex m_mutex;
    std::vector<std::string> m_passwords;
    std::thread m_thread;
};

// Sets an environment variable for the scope (this process and the CLIs it starts), then restores it.
class ScopedEnv {
public:
    ScopedEnv(const char* name, const QByteArray& value) : m_name(name), m_had(qEnvironmentVariableIsSet(name)), m_old(qgetenv(name))
    {
        qputenv(name, value);
    }
    ~ScopedEnv()
    {
        if (m_had)
            qputenv(m_name, m_old);
        else
            qunsetenv(m_name);
    }

private:
    const char* m_name;
    bool m_had;
    QByteArray m_old;
};

// A free TCP port on the loopback address.
int freeLoopbackPort()
{
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof address;
    bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address);
    getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
    close(fd);
    return ntohs(address.sin_port);
}

// A self-signed certificate for localhost and 127.0.0.1 (certFile, keyFile), made with openssl.
bool makeCertificate(const QString& certFile, const QString& keyFile, const QString& commonName, QString* error)
{
    QProcess openssl;
    openssl.setProcessChannelMode(QProcess::MergedChannels);
    openssl.start(QStringLiteral("openssl"),
                  {QStringLiteral("req"), QStringLiteral("-x509"), QStringLiteral("-newkey"), QStringLiteral("rsa:2048"),
                   QStringLiteral("-nodes"), QStringLiteral("-days"), QStringLiteral("2"), QStringLiteral("-subj"),
                   QStringLiteral("/CN=") + commonName, QStringLiteral("-addext"),
                   QStringLiteral("subjectAltName=DNS:localhost,IP:127.0.0.1"), QStringLiteral("-keyout"), keyFile,
                   QStringLiteral("-out"), certFile});
    const bool ok = openssl.waitForFinished(60000) && openssl.exitCode() == 0;
    if (!ok && error)
        *error = QString::fromUtf8(openssl.readAll());
    return ok;
}

const char* noEnvironment(const char*)
{
    return nullptr;
}

} // namespace

class TestLabConnection : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;
    test::PostgresCluster m_cluster;   // TLS on 127.0.0.1, started by the tests that need it
    int m_tlsPort = 0;
    QString m_caFile, m_otherCaFile;

    std::string fakeUrl(const FakeServer& fake, const std::string& extra = {}) const
    {
        return "host=127.0.0.1 port=" + std::to_string(fake.port()) + " dbname=posicast user=bench1 password=bench1-secret"
               + extra;
    }

    // The lab settings of the CLIs this test starts: a folder of its own.
    void isolateSettings() { qputenv("XDG_CONFIG_HOME", QFile::encodeName(m_dir.filePath(QStringLiteral("config")))); }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        isolateSettings();
        qunsetenv("PGSSLMODE");
        qunsetenv("PGHOST");
        qunsetenv("PGHOSTADDR");
        qunsetenv("PGPASSWORD");
    }

    // Where the sslmode is chosen: the connection string's, else PGSSLMODE, else verify-full for any
    // server reached over the network and libpq's prefer for a Unix socket or a loopback address.
    void theSslModeIsTheUsersElseVerifyFullOnTheNetwork()
    {
        const auto mode = [](const std::string& url, std::map<std::string, std::string> env = {}) {
            static std::map<std::string, std::string> current;
            current = std::move(env);
            const LabSslMode m = labSslMode(url, [](const char* name) -> const char* {
                const auto it = current.find(name);
                return it == current.end() ? nullptr : it->second.c_str();
            });
            return m.mode + (m.passed ? " passed" : "") + " / " + m.source;
        };
        const std::string network = "verify-full passed / the default for a server on the network";
        const std::string local = "prefer / libpq's default for a server on this machine";
        QCOMPARE(mode("host=labserver dbname=posicast user=bench1"), network);
        QCOMPARE(mode("postgresql://bench1@labserver/posicast"), network);
        QCOMPARE(mode("postgresql://bench1@10.0.0.5:5433/posicast"), network);
        QCOMPARE(mode("postgresql://bench1@[2001:db8::1]/posicast"), network);
        QCOMPARE(mode("host=localhost,labserver dbname=posicast"), network);        // any host on the network
        QCOMPARE(mode("host=localhost hostaddr=10.0.0.7 dbname=posicast"), network); // the address is what is reached
        QCOMPARE(mode("dbname=posicast", {{"PGHOST", "labserver"}}), network);
        QCOMPARE(mode("host=/run/postgresql dbname=posicast"), local);
        QCOMPARE(mode("postgresql:///posicast?host=/tmp/pg"), local);
        QCOMPARE(mode("host=localhost dbname=posicast"), local);
        QCOMPARE(mode("host=127.0.0.1 dbname=posicast"), local);
        QCOMPARE(mode("host=127.8.9.10 dbname=posicast"), local);
        QCOMPARE(mode("postgresql://bench1@[::1]/posicast"), local);
        QCOMPARE(mode("dbname=posicast"), local);   // libpq's default: the Unix socket
        QCOMPARE(mode("posicast"), local);          // a database name alone
        QCOMPARE(mode("host=labserver sslmode=disable"), std::string("disable / the connection string"));
        QCOMPARE(mode("postgresql://labserver/posicast?sslmode=require", {{"PGSSLMODE", "disable"}}),
                 std::string("require / the connection string"));
        QCOMPARE(mode("host=labserver", {{"PGSSLMODE", "verify-ca"}}), std::string("verify-ca / PGSSLMODE"));
        QCOMPARE(mode("host=localhost", {{"PGSSLMODE", "require"}}), std::string("require / PGSSLMODE"));

        QVERIFY(isLocalHost("::ffff:127.0.0.1"));
        QVERIFY(!isLocalHost("::ffff:10.0.0.1"));
        QVERIFY(!isLocalHost("128.0.0.1"));
        QVERIFY(!isLocalHost("localhost.example.org"));
        QVERIFY_THROWS_EXCEPTION(LabError, labSslMode("host=labserver password='unterminated", noEnvironment));
    }

    void passwordsAreRedacted()
    {
        QCOMPARE(redactedUrl("postgresql://bench1:bench1-secret@labserver/posicast"),
                 std::string("postgresql://bench1:***@labserver/posicast"));
        QCOMPARE(redactedUrl("postgres://bench1:p%40ss@labserver:5432/posicast?sslmode=require&password=again"),
                 std::string("postgres://bench1:***@labserver:5432/posicast?sslmode=require&password=***"));
        QCOMPARE(redactedUrl("host=labserver password = 'it\\'s me' user=bench1"),
                 std::string("host=labserver password = '***' user=bench1"));
        QCOMPARE(redactedUrl("host=labserver password='a b\\'c' user=bench1"), std::string("host=labserver password='***' user=bench1"));
        QCOMPARE(redactedUrl("host=labserver password=plain user=bench1"), std::string("host=labserver password=*** user=bench1"));
        QCOMPARE(redactedUrl("postgresql://bench1@labserver/posicast"), std::string("postgresql://bench1@labserver/posicast"));
        // In libpq's messages: the URL itself, the password as written and as decoded.
        const std::string url = "postgresql://bench1:p%40ss-word@labserver/posicast";
        QCOMPARE(redactSecrets("unexpected spaces found in \"" + url + "\"; p%40ss-word; p@ss-word", url),
                 std::string("unexpected spaces found in \"postgresql://bench1:***@labserver/posicast\"; ***; ***"));
    }

    // The fake server works: where TLS is only preferred (a loopback address, nothing chosen) libpq gives
    // it the password.
    void aFakeServerIsGivenThePasswordWhenTlsIsOnlyPreferred()
    {
        FakeServer fake;
        QVERIFY(fake.port() > 0);
        try {
            LabLibrary lab(fakeUrl(fake));
            QFAIL("the fake server let the login in");
        } catch (const LabRefused& e) {
            QVERIFY2(std::string(e.what()).find("bench1-secret") == std::string::npos, e.what());
        }
        QCOMPARE(fake.passwords(), std::vector<std::string>{"bench1-secret"});
    }

    void requireFromPgsslmodeSendsNoPassword()
    {
        FakeServer fake;
        const ScopedEnv env("PGSSLMODE", "require");
        try {
            LabLibrary lab(fakeUrl(fake));
            QFAIL("connected without TLS under PGSSLMODE=require");
        } catch (const LabRefused& e) {
            const std::string message = e.what();
            QVERIFY2(message.find("sslmode=require (PGSSLMODE)") != std::string::npos, e.what());
            QVERIFY2(message.find("bench1-secret") == std::string::npos, e.what());
        }
        QVERIFY(fake.connections() >= 1);
        QVERIFY(fake.passwords().empty());
    }

    void requireFromTheUrlSendsNoPassword()
    {
        FakeServer fake;
        QVERIFY_THROWS_EXCEPTION(LabRefused, LabLibrary(fakeUrl(fake, " sslmode=require")));
        QVERIFY_THROWS_EXCEPTION(LabRefused, LabLibrary("postgresql://bench1:bench1-secret@127.0.0.1:" + std::to_string(fake.port())
                                                        + "/posicast?sslmode=verify-full"));
        QVERIFY(fake.connections() >= 1);
        QVERIFY(fake.passwords().empty());
    }

    void requireFromLabConfigSendsNoPassword()
    {
        FakeServer fake;
        const test::CliResult config = test::runCli({QStringLiteral("lab"), QStringLiteral("config"), QStringLiteral("--host"),
                                                     QStringLiteral("127.0.0.1"), QStringLiteral("--port"), QString::number(fake.port()),
                                                     QStringLiteral("--user"), QStringLiteral("bench1"),
                                                     QStringLiteral("--sslmode"), QStringLiteral("require")});
        QVERIFY2(config.exitCode == 0, qPrintable(config.err));
        QVERIFY2(config.out.contains(QLatin1String("sslmode='require'")), qPrintable(config.out));
        const ScopedEnv password("PGPASSWORD", "bench1-secret");
        const test::CliResult status = test::runCli({QStringLiteral("lab"), QStringLiteral("status")});
        QCOMPARE(status.exitCode, 1);
        QVERIFY2(status.err.contains(QLatin1String("does not meet sslmode=require (the connection string)")), qPrintable(status.err));
        QVERIFY(!(status.out + status.err).contains(QLatin1String("bench1-secret")));
        QVERIFY(fake.connections() >= 1);
        QVERIFY(fake.passwords().empty());

        QVERIFY(!test::usageErrorProblem(test::runCli({QStringLiteral("lab"), QStringLiteral("config"), QStringLiteral("--sslmode"),
                                                       QStringLiteral("required")}),
                                         QStringLiteral("--sslmode: 'required'")).size());
        QVERIFY(!test::usageErrorProblem(test::runCli({QStringLiteral("lab"), QStringLiteral("config"), QStringLiteral("--sslrootcert"),
                                                       m_dir.filePath(QStringLiteral("none.crt"))}),
                                         QStringLiteral("--sslrootcert")).size());
    }

    // A real server with TLS on 127.0.0.1 and a throwaway certificate: verify-full against its CA connects
    // encrypted; against another CA it is refused, naming the mode; TLS is taken when merely preferred.
    void verifyFullChecksTheServersCertificate()
    {
        if (!test::PostgresCluster::available())
            QSKIP(qPrintable(test::PostgresCluster::missingMessage()));
        QString error;
        const QString cert = m_cluster.folder() + QStringLiteral("/server.crt"), key = m_cluster.folder() + QStringLiteral("/server.key");
        QVERIFY2(makeCertificate(cert, key, QStringLiteral("localhost"), &error), qPrintable(error));
        m_otherCaFile = m_dir.filePath(QStringLiteral("other.crt"));
        QVERIFY2(makeCertificate(m_otherCaFile, m_dir.filePath(QStringLiteral("other.key")), QStringLiteral("localhost"), &error),
                 qPrintable(error));
        m_caFile = m_dir.filePath(QStringLiteral("ca.crt"));
        QVERIFY(QFile::copy(cert, m_caFile));
        QFile::setPermissions(key, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
        if (geteuid() == 0) {
            const passwd* account = getpwnam("postgres");
            QVERIFY(account);
            QVERIFY(chown(QFile::encodeName(cert).constData(), account->pw_uid, account->pw_gid) == 0);
            QVERIFY(chown(QFile::encodeName(key).constData(), account->pw_uid, account->pw_gid) == 0);
        }
        m_tlsPort = freeLoopbackPort();
        m_cluster.listenOnLoopback(m_tlsPort, QStringLiteral("-c ssl=on -c ssl_cert_file=%1 -c ssl_key_file=%2").arg(cert, key));
        POSICAST_START_POSTGRES(m_cluster);
        QVERIFY2(m_cluster.exec("CREATE ROLE bench1 LOGIN PASSWORD 'bench1-secret'", &error), qPrintable(error));
        const std::string tcp = "host=127.0.0.1 port=" + std::to_string(m_tlsPort) + " dbname=posicast user=bench1 password=bench1-secret";

        {
            LabLibrary lab(tcp + " sslmode=verify-full sslrootcert=" + m_caFile.toStdString());
            QVERIFY(lab.encrypted());
            QCOMPARE(lab.role(), std::string("bench1"));
        }
        {
            LabLibrary lab(tcp);   // loopback: prefer, and the server offers TLS
            QVERIFY(lab.encrypted());
        }
        try {
            LabLibrary lab(tcp + " sslmode=verify-full sslrootcert=" + m_otherCaFile.toStdString());
            QFAIL("a certificate of another CA was taken");
        } catch (const LabRefused& e) {
            QVERIFY2(std::string(e.what()).find("does not meet sslmode=verify-full") != std::string::npos, e.what());
            QVERIFY2(std::string(e.what()).find("bench1-secret") == std::string::npos, e.what());
        }

        // The same through `lab config`.
        const test::CliResult config = test::runCli({QStringLiteral("lab"), QStringLiteral("config"), QStringLiteral("--host"),
                                                     QStringLiteral("127.0.0.1"), QStringLiteral("--port"), QString::number(m_tlsPort),
                                                     QStringLiteral("--user"), QStringLiteral("bench1"), QStringLiteral("--sslmode"),
                                                     QStringLiteral("verify-full"), QStringLiteral("--sslrootcert"), m_caFile});
        QVERIFY2(config.exitCode == 0, qPrintable(config.err));
        const ScopedEnv password("PGPASSWORD", "bench1-secret");
        const test::CliResult status = test::runCli({QStringLiteral("lab"), QStringLiteral("status")});
        // No schema on this database: the connection stands, the library is not there.
        QVERIFY2(status.err.contains(QLatin1String("holds no Posicast library yet")), qPrintable(status.err));
        const test::CliResult other = test::runCli({QStringLiteral("lab"), QStringLiteral("config"), QStringLiteral("--sslrootcert"), m_otherCaFile});
        QVERIFY2(other.exitCode == 0, qPrintable(other.err));
        const test::CliResult refused = test::runCli({QStringLiteral("lab"), QStringLiteral("status")});
        QCOMPARE(refused.exitCode, 1);
        QVERIFY2(refused.err.contains(QLatin1String("does not meet sslmode=verify-full")), qPrintable(refused.err));
        m_cluster.stop();
    }
};

QTEST_GUILESS_MAIN(TestLabConnection)
#include "tst_lab_connection.moc"
