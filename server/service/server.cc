#include "service/server.h"

#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "service/authenticator.h"
#include "service/call_log.h"
#include "service/db_target.h"
#include "service/health_service.h"
#include "service/job_service.h"
#include "service/parse_failure_interceptor.h"
#include "service/postgres_job_store.h"
#include "service/reflection_service.h"
#include "service/simulation_service.h"
#include "service/sqlite_job_store.h"
#include "service/store_monitor.h"
#include "service/stream_slots.h"
#include "text/pem.h"

namespace swingplate::service {
namespace {

Result<std::string> ReadFile(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::InvalidArgument(what, "cannot read file " + path);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// gRPC alone reports a file without a certificate or key as "cannot listen".
Status CheckPem(const std::string& text, std::string_view label, const std::string& path,
                const char* field) {
  if (HasPemBlock(text, label)) return Status::Ok();
  return Status::InvalidArgument(field, path + " holds no PEM " + std::string(label) +
                                            " (-----BEGIN " + std::string(label) + "-----)");
}

Result<std::shared_ptr<grpc::ServerCredentials>> Credentials(const ServerOptions& options) {
  if (options.tls_cert_file.empty() != options.tls_key_file.empty()) {
    return Status::InvalidArgument("tls", "--tls-cert and --tls-key go together");
  }
  if (options.tls_cert_file.empty() && !options.tls_client_ca_file.empty()) {
    return Status::InvalidArgument("tls", "--tls-client-ca needs --tls-cert and --tls-key");
  }
  if (options.tls_cert_file.empty()) return grpc::InsecureServerCredentials();
  Result<std::string> cert = ReadFile(options.tls_cert_file, "tls_cert");
  if (!cert.ok()) return cert.status();
  Result<std::string> key = ReadFile(options.tls_key_file, "tls_key");
  if (!key.ok()) return key.status();
  if (Status s = CheckPem(*cert, "CERTIFICATE", options.tls_cert_file, "tls_cert"); !s.ok()) {
    return s;
  }
  if (Status s = CheckPem(*key, "PRIVATE KEY", options.tls_key_file, "tls_key"); !s.ok()) return s;
  grpc::SslServerCredentialsOptions ssl;
  ssl.pem_key_cert_pairs.push_back({*key, *cert});
  if (!options.tls_client_ca_file.empty()) {
    Result<std::string> ca = ReadFile(options.tls_client_ca_file, "tls_client_ca");
    if (!ca.ok()) return ca.status();
    ssl.pem_root_certs = *ca;
    ssl.client_certificate_request = GRPC_SSL_REQUEST_AND_REQUIRE_CLIENT_CERTIFICATE_AND_VERIFY;
  }
  return grpc::SslServerCredentials(ssl);
}

Result<std::unique_ptr<JobStore>> OpenJobStore(const DbTarget& db,
                                               const std::string& password_file) {
  if (db.kind == DbTarget::Kind::kSqlite) {
    if (!password_file.empty()) {
      return Status::InvalidArgument("db_password_file", "is for a postgresql:// --db only");
    }
    Result<std::unique_ptr<SqliteJobStore>> sqlite = SqliteJobStore::Open(db.location);
    if (!sqlite.ok()) return sqlite.status();
    return std::unique_ptr<JobStore>(std::move(sqlite).value());
  }
  PostgresJobStore::Options options;
  options.uri = db.location;
  if (!password_file.empty()) {
    Result<std::string> password = ReadFile(password_file, "db_password_file");
    if (!password.ok()) return password.status();
    options.password = password->substr(0, password->find_first_of("\r\n"));
  }
  Result<std::unique_ptr<PostgresJobStore>> pg = PostgresJobStore::Open(std::move(options));
  if (!pg.ok()) return pg.status();
  return std::unique_ptr<JobStore>(std::move(pg).value());
}

// For the "listening" log line.
std::string AuthMode(const ServerOptions& options) {
  std::string mode;
  if (!options.token_file.empty()) mode = "tokens";
  if (!options.tls_client_ca_file.empty()) mode += mode.empty() ? "certificates" : "+certificates";
  return mode.empty() ? "off" : mode;
}

}  // namespace

const char* const kSimulationServiceName = v1::SimulationService::service_full_name();
const char* const kJobServiceName = v1::JobService::service_full_name();

Result<std::unique_ptr<SwingplateServer>> SwingplateServer::Start(const ServerOptions& options) {
  Result<std::shared_ptr<grpc::ServerCredentials>> credentials = Credentials(options);
  if (!credentials.ok()) return credentials.status();

  Result<std::unique_ptr<Authenticator>> auth = Authenticator::Create(
      {options.token_file, !options.tls_client_ca_file.empty(), options.admins});
  if (!auth.ok()) return auth.status();
  if (Status exposed =
          CheckExposure(options.listen, (*auth)->enabled(), options.allow_unauthenticated);
      !exposed.ok()) {
    return exposed;
  }

  std::unique_ptr<SwingplateServer> s(new SwingplateServer());
  s->auth_ = std::move(auth).value();
  Result<DbTarget> db = ParseDbTarget(options.db_path);
  if (!db.ok()) return db.status();
  Result<std::unique_ptr<JobStore>> store = OpenJobStore(*db, options.db_password_file);
  if (!store.ok()) return store.status();
  s->store_ = std::move(store).value();
  s->pool_ = std::make_unique<WorkerPool>(options.threads);
  s->control_ = std::make_unique<WorkerPool>(1);
  s->writer_ = std::make_unique<WorkerPool>(1);
  s->env_.writer = s->writer_.get();
  s->env_.pool = s->pool_.get();
  s->env_.control = s->control_.get();
  s->env_.limits = options.limits;
  s->env_.auth = s->auth_.get();
  s->env_.stream_queue_messages = options.stream_queue_messages;
  s->env_.park_after = options.park_after;
  s->env_.max_stream_restarts = options.max_stream_restarts;
  s->env_.stream_stall_timeout = options.stream_stall_timeout;
  s->streams_ = std::make_unique<StreamSlots>(options.limits.max_concurrent_streams);
  s->env_.streams = s->streams_.get();
  // Every name NOT_SERVING until the server listens.
  s->health_ = std::make_unique<HealthService>();
  for (const char* name : {"", kSimulationServiceName, kJobServiceName}) {
    s->health_->SetServing(name, false);
  }
  s->env_.health = s->health_.get();
  s->jobs_ = std::make_unique<JobManager>(s->store_.get(), &s->env_, options.job_retention);
  s->simulation_ = std::make_unique<SimulationServiceImpl>(&s->env_);
  s->job_service_ = std::make_unique<JobServiceImpl>(s->jobs_.get(), &s->env_);
  Result<std::unique_ptr<ReflectionDatabase>> reflection = ReflectionDatabase::Create(
      {kSimulationServiceName, kJobServiceName, grpc::health::v1::Health::service_full_name(),
       "grpc.reflection.v1.ServerReflection", "grpc.reflection.v1alpha.ServerReflection"});
  if (!reflection.ok()) return reflection.status();
  s->reflection_ = std::move(reflection).value();
  s->reflection_v1_ = NewReflectionV1Service(s->reflection_.get());
  s->reflection_v1alpha_ = NewReflectionV1AlphaService(s->reflection_.get());

  grpc::ServerBuilder builder;
  builder.AddListeningPort(options.listen, *credentials, &s->port_);
  builder.SetMaxReceiveMessageSize(
      static_cast<int>(std::min<uint64_t>(options.limits.max_message_bytes, INT32_MAX)));
  if (options.max_connection_age.count() > 0) {
    builder.AddChannelArgument(
        GRPC_ARG_MAX_CONNECTION_AGE_MS,
        static_cast<int>(std::min<int64_t>(options.max_connection_age.count(), INT32_MAX)));
    // No forced close afterwards: a stream in progress keeps its connection.
    builder.AddChannelArgument(GRPC_ARG_MAX_CONNECTION_AGE_GRACE_MS, INT32_MAX);
  }
  builder.RegisterService(s->simulation_.get());
  builder.RegisterService(s->job_service_.get());
  builder.RegisterService(s->health_.get());
  builder.RegisterService(s->reflection_v1_.get());
  builder.RegisterService(s->reflection_v1alpha_.get());
  std::vector<std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>> interceptors;
  interceptors.push_back(MakeParseFailureInterceptorFactory());
  builder.experimental().SetInterceptorCreators(std::move(interceptors));
  s->server_ = builder.BuildAndStart();
  if (!s->server_ || s->port_ == 0) {
    s->jobs_->Pause();
    s->pool_->Stop();
    s->control_->Stop();
    s->writer_->Stop();
    std::string why = "cannot listen on " + options.listen;
    if (!options.tls_cert_file.empty()) {
      why += " (or gRPC refused the TLS pair: is " + options.tls_key_file +
             " the private key of the certificate in " + options.tls_cert_file + "?)";
    }
    return Status::FailedPrecondition(why);
  }
  if (Status resumed = s->jobs_->ResumeUnfinished(); !resumed.ok()) {
    Log(LogLevel::kError, "jobs not resumed", {{"error", resumed.message()}});
  }
  s->health_->SetAllServing(true);
  JobManager* jobs = s->jobs_.get();
  s->store_monitor_ =
      std::make_unique<StoreMonitor>(s->store_.get(), s->health_.get(), kJobServiceName, [jobs] {
        if (Status resumed = jobs->ResumeIfWanted(); !resumed.ok()) {
          Log(LogLevel::kError, "jobs not resumed", {{"error", resumed.message()}});
        }
      });
  Log(LogLevel::kInfo, "listening",
      {{"address", options.listen},
       {"port", std::to_string(s->port_)},
       {"threads", std::to_string(s->pool_->size())},
       {"db", db->shown},
       {"tls", options.tls_cert_file.empty() ? "off" : "on"},
       {"auth", AuthMode(options)}});
  return s;
}

void SwingplateServer::Shutdown(std::chrono::milliseconds grace,
                                std::chrono::milliseconds drain_delay) {
  if (shut_down_) return;
  shut_down_ = true;
  if (store_monitor_) store_monitor_->Stop();
  Log(LogLevel::kInfo, "draining",
      {{"grace_ms", std::to_string(grace.count())},
       {"drain_delay_ms", std::to_string(drain_delay.count())}});
  health_->Shutdown();
  if (drain_delay.count() > 0) std::this_thread::sleep_for(drain_delay);
  health_->EndWatches();
  jobs_->Pause();
  server_->Shutdown(std::chrono::system_clock::now() + grace);
  pool_->Stop();
  control_->Stop();
  writer_->Stop();
  Log(LogLevel::kInfo, "stopped", {});
}

SwingplateServer::~SwingplateServer() {
  if (server_) Shutdown(std::chrono::milliseconds(0));
}

}  // namespace swingplate::service
