// Authentication (service/authenticator.h, docs/security.md) against real
// servers over loopback: the token file's format and errors, bearer tokens on
// every API method (missing or unknown: UNAUTHENTICATED, never echoed),
// health and reflection open, jobs visible only to their owner and admins,
// the owner migration of old job databases, and the refusal to listen
// beyond loopback without authentication.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "service/token_file.h"
#include "service_test_support.h"

namespace swingplate::testing {
namespace {

using std::chrono::seconds;

constexpr const char* kAliceToken = "alice-0123456789abcdef";
constexpr const char* kBobToken = "bob-0123456789abcdef";
constexpr const char* kRootToken = "root-0123456789abcdef";

std::string WriteFile(const TempDir& dir, const std::string& name, const std::string& text) {
  const std::string path = dir.File(name);
  std::ofstream(path) << text;
  return path;
}

std::string TokenFile(const TempDir& dir) {
  return WriteFile(dir, "tokens",
                   std::string("# principals of the test\n\n") + kAliceToken + " alice\n" +
                       kBobToken + "\tbob\n" + kRootToken + " root admin\n");
}

// The token's metadata ("" sends none) and a generous deadline.
void Authorize(grpc::ClientContext* context, const std::string& token) {
  if (!token.empty()) context->AddMetadata("authorization", "Bearer " + token);
  context->set_deadline(std::chrono::system_clock::now() + seconds(30));
}

grpc::Status ModelInfo(Stubs& stubs, const std::string& token) {
  grpc::ClientContext context;
  Authorize(&context, token);
  v1::ModelInfo info;
  return stubs.sim->GetModelInfo(&context, {}, &info);
}

TEST(TokenFileTest, ParsesPrincipalsAdminsAndComments) {
  auto entries = service::ParseTokenFile(
      "# comment\n\n  tok-aaaaaaaaaaaaaaaa  alice \r\ntok-bbbbbbbbbbbbbbbb alice admin\n", "f");
  ASSERT_TRUE(entries.ok()) << entries.status().message();
  ASSERT_EQ(entries->size(), 2u);
  EXPECT_EQ((*entries)[0].principal, "alice");
  EXPECT_FALSE((*entries)[0].admin);
  EXPECT_EQ((*entries)[1].token, "tok-bbbbbbbbbbbbbbbb");
  EXPECT_TRUE((*entries)[1].admin);
}

TEST(TokenFileTest, ErrorsNameFileAndLineButNeverTheToken) {
  const std::string secret = "secret-0123456789abcdef";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"# ok\n" + secret + "\n", "line 2: expected 'TOKEN PRINCIPAL'"},
      {secret + " alice root\n", "line 1: expected"},
      {"x alice\n" + secret + " bob\n", "line 1: the token must be 16 to 4096"},
      {secret + " alice\n" + secret + " bob\n", "line 2: the token is listed twice"},
      {"\n# nothing\n", "lists no token"}};
  for (const auto& [text, expected] : cases) {
    auto entries = service::ParseTokenFile(text, "/etc/tokens");
    ASSERT_FALSE(entries.ok()) << text;
    EXPECT_NE(entries.status().message().find("token file /etc/tokens"), std::string::npos);
    EXPECT_NE(entries.status().message().find(expected), std::string::npos)
        << entries.status().message();
    EXPECT_EQ(entries.status().message().find("secret"), std::string::npos)
        << entries.status().message();
  }
}

class BearerTokenTest : public ::testing::Test {
 protected:
  static service::ServerOptions WithTokens(const TempDir& dir) {
    service::ServerOptions options = InProcessServer::Options();
    options.token_file = TokenFile(dir);
    return options;
  }
  TempDir dir_;
  InProcessServer server_{WithTokens(dir_)};
};

TEST_F(BearerTokenTest, NoTokenOrAnUnknownOneIsUnauthenticatedOnEveryMethod) {
  const std::string wrong = "guess-0123456789abcdef";
  for (const std::string& token : {std::string(), wrong, std::string(kAliceToken) + "x"}) {
    SCOPED_TRACE(token);
    std::vector<grpc::Status> statuses;
    statuses.push_back(ModelInfo(server_.stubs(), token));
    {
      grpc::ClientContext context;
      Authorize(&context, token);
      v1::SimulateRequest request;
      *request.mutable_scenario() = ScenarioMessage();
      statuses.push_back(ReadSimulate(server_.sim(), request, &context).status);
    }
    {
      grpc::ClientContext context;
      Authorize(&context, token);
      v1::ListJobsResponse page;
      statuses.push_back(server_.jobs().ListJobs(&context, {}, &page));
    }
    {
      grpc::ClientContext context;
      Authorize(&context, token);
      v1::WatchJobRequest request;
      request.set_job_id("job-1");
      auto reader = server_.jobs().WatchJob(&context, request);
      v1::JobUpdate update;
      EXPECT_FALSE(reader->Read(&update));
      statuses.push_back(reader->Finish());
    }
    {
      grpc::ClientContext context;
      Authorize(&context, token);
      v1::SubmitJobRequest request;
      request.set_request_id("r");
      *request.mutable_scenario() = ScenarioMessage();
      v1::Job job;
      statuses.push_back(server_.jobs().SubmitJob(&context, request, &job));
    }
    for (const grpc::Status& s : statuses) {
      EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAUTHENTICATED) << s.error_message();
      EXPECT_EQ(s.error_message().find("0123456789"), std::string::npos) << s.error_message();
    }
  }
}

TEST_F(BearerTokenTest, KnownTokensAreServedAndHealthAndReflectionStayOpen) {
  for (const char* token : {kAliceToken, kBobToken, kRootToken}) {
    const grpc::Status s = ModelInfo(server_.stubs(), token);
    EXPECT_TRUE(s.ok()) << s.error_message();
  }
  grpc::ClientContext context;
  Authorize(&context, kAliceToken);
  v1::SimulateRequest request;
  *request.mutable_scenario() = ScenarioMessage();
  StreamRecord stream = ReadSimulate(server_.sim(), request, &context);
  EXPECT_TRUE(stream.status.ok()) << stream.status.error_message();
  EXPECT_TRUE(stream.summary.has_value());
  // No credentials needed for probes and tools.
  EXPECT_EQ(HealthStatus(server_.stubs().channel), 1);
  EXPECT_FALSE(ReflectedServices(server_.stubs().channel).empty());
}

TEST_F(BearerTokenTest, AMalformedAuthorizationHeaderIsUnauthenticated) {
  grpc::ClientContext context;
  context.AddMetadata("authorization", std::string("Basic ") + kAliceToken);
  v1::ModelInfo info;
  const grpc::Status s = server_.sim().GetModelInfo(&context, {}, &info);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(s.error_message().find(kAliceToken), std::string::npos);
}

// Job calls of one principal on a token-protected server.
class Caller {
 public:
  Caller(Stubs& stubs, std::string token) : stubs_(stubs), token_(std::move(token)) {}

  grpc::Status Submit(const std::string& request_id, v1::Job* job) {
    v1::SubmitJobRequest request;
    request.set_request_id(request_id);
    *request.mutable_sweep() = LinearSweep(EndlessScenario(), "stiffness", 1e8, 6e8, 4);
    return Unary(&v1::JobService::Stub::SubmitJob, request, job);
  }
  grpc::Status Get(const std::string& id, v1::Job* job) {
    v1::GetJobRequest request;
    request.set_job_id(id);
    return Unary(&v1::JobService::Stub::GetJob, request, job);
  }
  grpc::Status Cancel(const std::string& id, v1::Job* job) {
    v1::CancelJobRequest request;
    request.set_job_id(id);
    return Unary(&v1::JobService::Stub::CancelJob, request, job);
  }
  grpc::Status Results(const std::string& id) {
    v1::GetJobResultsRequest request;
    request.set_job_id(id);
    v1::GetJobResultsResponse page;
    return Unary(&v1::JobService::Stub::GetJobResults, request, &page);
  }
  // The watch's status; `*updates` gets how many updates it sent.
  grpc::Status Watch(const std::string& id, size_t* updates) {
    v1::WatchJobRequest request;
    request.set_job_id(id);
    grpc::ClientContext context;
    Authorize(&context, token_);
    auto reader = stubs_.jobs->WatchJob(&context, request);
    v1::JobUpdate update;
    *updates = 0;
    while (reader->Read(&update)) ++*updates;
    return reader->Finish();
  }
  std::vector<std::string> List() {
    std::vector<std::string> ids;
    grpc::ClientContext context;
    Authorize(&context, token_);
    v1::ListJobsResponse page;
    EXPECT_TRUE(stubs_.jobs->ListJobs(&context, {}, &page).ok());
    for (const v1::Job& job : page.jobs()) ids.push_back(job.job_id());
    return ids;
  }

 private:
  template <class Request, class Response>
  grpc::Status Unary(grpc::Status (v1::JobService::Stub::*method)(grpc::ClientContext*,
                                                                  const Request&, Response*),
                     const Request& request, Response* response) {
    grpc::ClientContext context;
    Authorize(&context, token_);
    return (stubs_.jobs.get()->*method)(&context, request, response);
  }

  Stubs& stubs_;
  const std::string token_;
};

bool Contains(const std::vector<std::string>& ids, const std::string& id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

void ExpectNotFoundLikeAnUnknownJob(const grpc::Status& s, const std::string& id) {
  EXPECT_EQ(s.error_code(), grpc::StatusCode::NOT_FOUND) << s.error_message();
  EXPECT_EQ(s.error_message(), "job_id: no job \"" + id + "\"");
}

TEST_F(BearerTokenTest, AnotherPrincipalCannotSeeWatchFetchOrCancelAJob) {
  Caller alice(server_.stubs(), kAliceToken), bob(server_.stubs(), kBobToken),
      root(server_.stubs(), kRootToken);
  v1::Job job;
  ASSERT_TRUE(alice.Submit("run-1", &job).ok());
  ASSERT_EQ(job.state(), v1::JOB_STATE_RUNNING);
  const std::string id = job.job_id();
  v1::Job seen;
  ExpectNotFoundLikeAnUnknownJob(bob.Get(id, &seen), id);
  ExpectNotFoundLikeAnUnknownJob(bob.Results(id), id);
  size_t updates = 0;
  ExpectNotFoundLikeAnUnknownJob(bob.Watch(id, &updates), id);
  EXPECT_EQ(updates, 0u);  // nothing about the job was sent
  ExpectNotFoundLikeAnUnknownJob(bob.Cancel(id, &seen), id);
  EXPECT_FALSE(Contains(bob.List(), id));
  // The unknown job answers the same: nothing tells bob that alice's exists.
  ExpectNotFoundLikeAnUnknownJob(bob.Get("job-unknown", &seen), "job-unknown");
  // Bob's cancel changed nothing; alice sees her job, the admin everyone's.
  ASSERT_TRUE(alice.Get(id, &seen).ok());
  EXPECT_EQ(seen.state(), v1::JOB_STATE_RUNNING);
  EXPECT_TRUE(Contains(alice.List(), id));
  EXPECT_TRUE(alice.Results(id).ok());
  ASSERT_TRUE(root.Get(id, &seen).ok());
  EXPECT_TRUE(Contains(root.List(), id));

  // request_id is per principal: bob's "run-1" is a job of his own.
  v1::Job bobs;
  ASSERT_TRUE(bob.Submit("run-1", &bobs).ok());
  EXPECT_NE(bobs.job_id(), id);
  v1::Job again;
  ASSERT_TRUE(alice.Submit("run-1", &again).ok());
  EXPECT_EQ(again.job_id(), id);  // alice's retry finds her own job
  EXPECT_EQ(bob.List(), std::vector<std::string>{bobs.job_id()});
  EXPECT_FALSE(Contains(alice.List(), bobs.job_id()));

  // The admin may cancel anyone's job; the owner her own.
  v1::Job cancelled;
  ASSERT_TRUE(root.Cancel(bobs.job_id(), &cancelled).ok());
  EXPECT_EQ(cancelled.state(), v1::JOB_STATE_CANCELLED);
  ASSERT_TRUE(alice.Cancel(id, &cancelled).ok());
  EXPECT_EQ(cancelled.state(), v1::JOB_STATE_CANCELLED);
  EXPECT_TRUE(alice.Watch(id, &updates).ok());  // a finished job's watch ends at once
  EXPECT_GE(updates, 2u);
}

// A job database as written before jobs had owners, with one finished job.
void WriteOldDatabase(const std::string& path, const std::string& job_id,
                      const std::string& request_id) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, R"sql(
CREATE TABLE jobs (
  seq        INTEGER PRIMARY KEY AUTOINCREMENT,
  job_id     TEXT NOT NULL UNIQUE,
  request_id TEXT NOT NULL UNIQUE,
  state      INTEGER NOT NULL,
  job        BLOB NOT NULL,
  request    BLOB NOT NULL
);
CREATE TABLE results (
  job_id      TEXT NOT NULL,
  point_index INTEGER NOT NULL,
  arrival     INTEGER NOT NULL,
  result      BLOB NOT NULL,
  PRIMARY KEY (job_id, point_index)
);)sql",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  v1::SubmitJobRequest request;
  request.set_request_id(request_id);
  *request.mutable_scenario() = ScenarioMessage();
  v1::Job job;
  job.set_job_id(job_id);
  job.set_request_id(request_id);
  job.set_state(v1::JOB_STATE_SUCCEEDED);
  const std::string job_bytes = job.SerializeAsString(),
                    request_bytes = request.SerializeAsString();
  sqlite3_stmt* insert = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db,
                               "INSERT INTO jobs (job_id, request_id, state, job, request) "
                               "VALUES (?, ?, ?, ?, ?)",
                               -1, &insert, nullptr),
            SQLITE_OK);
  sqlite3_bind_text(insert, 1, job_id.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(insert, 2, request_id.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_int(insert, 3, v1::JOB_STATE_SUCCEEDED);
  sqlite3_bind_blob(insert, 4, job_bytes.data(), static_cast<int>(job_bytes.size()),
                    SQLITE_TRANSIENT);
  sqlite3_bind_blob(insert, 5, request_bytes.data(), static_cast<int>(request_bytes.size()),
                    SQLITE_TRANSIENT);
  EXPECT_EQ(sqlite3_step(insert), SQLITE_DONE);
  sqlite3_finalize(insert);
  sqlite3_close(db);
}

TEST(OwnerMigrationTest, JobsOfAnOldFileBelongToNobodyAdminsAndUnauthenticatedModeSeeThem) {
  TempDir dir;
  const std::string db = dir.File("old.sqlite");
  WriteOldDatabase(db, "job-old", "old-request");
  {
    service::ServerOptions options = InProcessServer::Options();
    options.db_path = db;
    InProcessServer server(options);
    Caller anyone(server.stubs(), "");
    EXPECT_EQ(anyone.List(), std::vector<std::string>{"job-old"});
    v1::Job job;
    ASSERT_TRUE(anyone.Get("job-old", &job).ok());
    EXPECT_EQ(job.state(), v1::JOB_STATE_SUCCEEDED);
    // Its request_id stays taken (by the unnamed owner): a different request is refused.
    EXPECT_EQ(anyone.Submit("old-request", &job).error_code(), grpc::StatusCode::ALREADY_EXISTS);
  }
  service::ServerOptions options = InProcessServer::Options();
  options.db_path = db;  // opened a second time: already migrated
  options.token_file = TokenFile(dir);
  InProcessServer server(options);
  Caller alice(server.stubs(), kAliceToken), root(server.stubs(), kRootToken);
  v1::Job job;
  ExpectNotFoundLikeAnUnknownJob(alice.Get("job-old", &job), "job-old");
  EXPECT_TRUE(alice.List().empty());
  EXPECT_EQ(root.List(), std::vector<std::string>{"job-old"});
  ASSERT_TRUE(alice.Submit("old-request", &job).ok());  // her own key space
  EXPECT_NE(job.job_id(), "job-old");
  v1::Job cancelled;
  EXPECT_TRUE(alice.Cancel(job.job_id(), &cancelled).ok());
  EXPECT_EQ(root.List(), (std::vector<std::string>{"job-old", job.job_id()}));
}

// A CA, a server certificate for localhost and client certificates whose
// subject CN is the principal, made with openssl in `dir`.
bool MakeCertificates(const TempDir& dir, const std::vector<std::string>& clients) {
  const std::string d = dir.path() + "/";
  const std::string key = " -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes ";
  std::string script =
      "cd " + d + " && printf 'subjectAltName=DNS:localhost,IP:127.0.0.1\\n' > san.ext" +
      " && openssl req -x509" + key + "-days 1 -subj /CN=test-ca -keyout ca.key -out ca.pem" +
      " && openssl req" + key + "-subj /CN=localhost -keyout server.key -out server.csr" +
      " && openssl x509 -req -in server.csr -CA ca.pem -CAkey ca.key -CAcreateserial" +
      " -days 1 -extfile san.ext -out server.pem";
  for (const std::string& c : clients) {
    script += " && openssl req" + key + "-subj /CN=" + c + " -keyout " + c + ".key -out " + c +
              ".csr && openssl x509 -req -in " + c + ".csr -CA ca.pem -CAkey ca.key" +
              " -CAcreateserial -days 1 -out " + c + ".pem";
  }
  return std::system(("(" + script + ") > /dev/null 2>&1").c_str()) == 0;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A TLS channel to localhost:port presenting `client`'s certificate ("" none).
std::shared_ptr<grpc::Channel> TlsChannel(const TempDir& dir, int port, const std::string& client) {
  grpc::SslCredentialsOptions ssl;
  ssl.pem_root_certs = ReadText(dir.File("ca.pem"));
  if (!client.empty()) {
    ssl.pem_cert_chain = ReadText(dir.File(client + ".pem"));
    ssl.pem_private_key = ReadText(dir.File(client + ".key"));
  }
  grpc::ChannelArguments args;
  args.SetSslTargetNameOverride("localhost");
  return grpc::CreateCustomChannel("127.0.0.1:" + std::to_string(port), grpc::SslCredentials(ssl),
                                   args);
}

TEST(ClientCertificateTest, TheCertificatesSubjectIsThePrincipal) {
  TempDir dir;
  if (!MakeCertificates(dir, {"alice", "bob", "root"})) GTEST_SKIP() << "openssl failed";
  service::ServerOptions options = InProcessServer::Options();
  options.tls_cert_file = dir.File("server.pem");
  options.tls_key_file = dir.File("server.key");
  options.tls_client_ca_file = dir.File("ca.pem");
  options.admins = {"root"};
  InProcessServer server(options);
  Stubs alice_stubs(TlsChannel(dir, server.port(), "alice"));
  Stubs bob_stubs(TlsChannel(dir, server.port(), "bob"));
  Stubs root_stubs(TlsChannel(dir, server.port(), "root"));
  Caller alice(alice_stubs, ""), bob(bob_stubs, ""), root(root_stubs, "");
  v1::Job job;
  ASSERT_TRUE(alice.Submit("cert-run", &job).ok());
  v1::Job seen;
  ExpectNotFoundLikeAnUnknownJob(bob.Get(job.job_id(), &seen), job.job_id());
  EXPECT_TRUE(bob.List().empty());
  EXPECT_EQ(alice.List(), std::vector<std::string>{job.job_id()});
  EXPECT_EQ(root.List(), std::vector<std::string>{job.job_id()});  // --admin root
  ASSERT_TRUE(alice.Cancel(job.job_id(), &seen).ok());
  // Without a client certificate the handshake itself fails.
  Stubs anonymous(TlsChannel(dir, server.port(), ""));
  EXPECT_EQ(ModelInfo(anonymous, "").error_code(), grpc::StatusCode::UNAVAILABLE);
}

TEST(UnauthenticatedModeTest, LoopbackWithoutTokenFileWorksAsBefore) {
  InProcessServer server;
  EXPECT_TRUE(ModelInfo(server.stubs(), "").ok());
  // A token sent to a server without a token file is ignored.
  EXPECT_TRUE(ModelInfo(server.stubs(), kAliceToken).ok());
}

TEST(UnauthenticatedModeTest, NonLoopbackAddressIsRefusedWithoutAuthentication) {
  TempDir dir;
  service::ServerOptions options = InProcessServer::Options();
  options.db_path = dir.File("jobs.sqlite");
  for (const char* listen : {"0.0.0.0:0", "[::]:0", "example.com:0"}) {
    options.listen = listen;
    auto refused = service::SwingplateServer::Start(options);
    ASSERT_FALSE(refused.ok()) << listen;
    EXPECT_NE(refused.status().message().find("--allow-unauthenticated"), std::string::npos)
        << refused.status().message();
    EXPECT_NE(refused.status().message().find("--token-file"), std::string::npos);
  }
  options.listen = "0.0.0.0:0";
  options.allow_unauthenticated = true;
  auto allowed = service::SwingplateServer::Start(options);
  ASSERT_TRUE(allowed.ok()) << allowed.status().message();
  (*allowed)->Shutdown(std::chrono::milliseconds(0));
  allowed->reset();
  options.allow_unauthenticated = false;
  options.token_file = TokenFile(dir);
  auto with_tokens = service::SwingplateServer::Start(options);
  ASSERT_TRUE(with_tokens.ok()) << with_tokens.status().message();
  (*with_tokens)->Shutdown(std::chrono::milliseconds(0));
}

TEST(ServerBinaryAuthTest, RefusesNonLoopbackWithoutAuthenticationAndBadTokenFiles) {
  TempDir dir;
  ServerExit exposed = RunServerToExit({"--db", dir.File("a.sqlite"), "--listen", "0.0.0.0:0"});
  EXPECT_EQ(exposed.code, 1) << exposed.stderr_text;
  EXPECT_NE(exposed.stderr_text.find("--allow-unauthenticated"), std::string::npos)
      << exposed.stderr_text;
  const std::string bad = WriteFile(dir, "bad-tokens", "secret-0123456789abcdef\n");
  ServerExit broken = RunServerToExit({"--db", dir.File("b.sqlite"), "--token-file", bad});
  EXPECT_EQ(broken.code, 1) << broken.stderr_text;
  EXPECT_NE(broken.stderr_text.find(bad + " line 1"), std::string::npos) << broken.stderr_text;
  EXPECT_EQ(broken.stderr_text.find("secret"), std::string::npos) << broken.stderr_text;
}

TEST(ServerBinaryAuthTest, TokenFileProtectsTheBinaryToo) {
  TempDir dir;
  ChildServer child({"--db", dir.File("jobs.sqlite"), "--token-file", TokenFile(dir)});
  Stubs stubs(Connect(child.port()));
  EXPECT_EQ(ModelInfo(stubs, "").error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_TRUE(ModelInfo(stubs, kBobToken).ok());
}

}  // namespace
}  // namespace swingplate::testing
