#include "hmd_planner/rl/sac_agent.h"

#include <ATen/CPUGeneratorImpl.h>

#include <cmath>

namespace hmd_planner {
namespace {

// Bounds of the actor's log standard deviation (the usual SAC clamp).
constexpr double kLogStdMin = -20.0;
constexpr double kLogStdMax = 2.0;

MlpConfig actorConfig(int obs_dim, int action_dim, int hidden) {
  return {obs_dim, {hidden, hidden}, 2 * action_dim};
}
MlpConfig criticConfig(int obs_dim, int action_dim, int hidden) {
  return {obs_dim + action_dim, {hidden, hidden}, 1};
}

void copyParameters(Mlp& from, Mlp& to) {
  torch::NoGradGuard no_grad;
  auto source = from->parameters();
  auto target = to->parameters();
  for (size_t i = 0; i < source.size(); ++i) target[i].copy_(source[i]);
}

std::pair<torch::Tensor, torch::Tensor> meanAndLogStd(Mlp& actor, const torch::Tensor& obs,
                                                      int action_dim) {
  const torch::Tensor out = actor->forward(obs);
  return {out.slice(1, 0, action_dim),
          out.slice(1, action_dim, 2 * action_dim).clamp(kLogStdMin, kLogStdMax)};
}

}  // namespace

SacAgent::SacAgent(int obs_dim, int action_dim, const SacHyperParameters& hyper, uint64_t seed)
    : obs_dim_(obs_dim),
      action_dim_(action_dim),
      hyper_(hyper),
      target_entropy_(-static_cast<double>(action_dim)),
      generator_(at::make_generator<at::CPUGeneratorImpl>(seed)) {
  // Initial weights come from the global generator: seed it so that a run is reproducible.
  torch::manual_seed(seed);
  actor_ = Mlp(actorConfig(obs_dim, action_dim, hyper.hidden));
  q1_ = Mlp(criticConfig(obs_dim, action_dim, hyper.hidden));
  q2_ = Mlp(criticConfig(obs_dim, action_dim, hyper.hidden));
  q1_target_ = Mlp(criticConfig(obs_dim, action_dim, hyper.hidden));
  q2_target_ = Mlp(criticConfig(obs_dim, action_dim, hyper.hidden));
  copyParameters(q1_, q1_target_);
  copyParameters(q2_, q2_target_);
  for (auto& p : q1_target_->parameters()) p.set_requires_grad(false);
  for (auto& p : q2_target_->parameters()) p.set_requires_grad(false);
  log_alpha_ = torch::full({1}, std::log(hyper.initial_alpha), torch::requires_grad());
  const auto options = torch::optim::AdamOptions(hyper.learning_rate);
  actor_optimizer_ = std::make_unique<torch::optim::Adam>(actor_->parameters(), options);
  std::vector<torch::Tensor> critic_parameters = q1_->parameters();
  for (const auto& p : q2_->parameters()) critic_parameters.push_back(p);
  critic_optimizer_ = std::make_unique<torch::optim::Adam>(critic_parameters, options);
  alpha_optimizer_ =
      std::make_unique<torch::optim::Adam>(std::vector<torch::Tensor>{log_alpha_}, options);
}

std::pair<torch::Tensor, torch::Tensor> SacAgent::sampleWithLogProb(const torch::Tensor& obs) {
  const auto [mean, log_std] = meanAndLogStd(actor_, obs, action_dim_);
  const torch::Tensor std = log_std.exp();
  const torch::Tensor noise = at::randn(mean.sizes(), generator_, mean.options());
  const torch::Tensor u = mean + std * noise;
  const torch::Tensor action = torch::tanh(u);
  // log N(u; mean, std) minus the log-Jacobian of tanh, written stably:
  // log(1 - tanh(u)^2) = 2 (log 2 - u - softplus(-2u)).
  const double half_log_two_pi = 0.5 * std::log(2.0 * M_PI);
  const torch::Tensor gaussian = (-0.5 * noise.pow(2) - log_std - half_log_two_pi).sum(1);
  const torch::Tensor squash =
      (2.0 * (std::log(2.0) - u - torch::nn::functional::softplus(-2.0 * u))).sum(1);
  return {action, gaussian - squash};
}

torch::Tensor SacAgent::minQ(Mlp& q1, Mlp& q2, const torch::Tensor& obs,
                             const torch::Tensor& actions) {
  const torch::Tensor input = torch::cat({obs, actions}, 1);
  return torch::min(q1->forward(input), q2->forward(input)).squeeze(1);
}

torch::Tensor SacAgent::act(const torch::Tensor& observations, bool deterministic) {
  torch::NoGradGuard no_grad;
  if (deterministic) return torch::tanh(meanAndLogStd(actor_, observations, action_dim_).first);
  return sampleWithLogProb(observations).first;
}

SacUpdateStats SacAgent::update(const torch::Tensor& obs, const torch::Tensor& actions,
                                const torch::Tensor& rewards, const torch::Tensor& next_obs,
                                const torch::Tensor& terminals) {
  SacUpdateStats stats;
  const torch::Tensor alpha = log_alpha_.exp().detach();
  torch::Tensor target;
  {
    torch::NoGradGuard no_grad;
    const auto [next_actions, next_log_prob] = sampleWithLogProb(next_obs);
    const torch::Tensor next_q =
        minQ(q1_target_, q2_target_, next_obs, next_actions) - alpha * next_log_prob;
    target = rewards + hyper_.discount * (1.0 - terminals) * next_q;
  }
  const torch::Tensor input = torch::cat({obs, actions}, 1);
  const torch::Tensor critic_loss = torch::mse_loss(q1_->forward(input).squeeze(1), target) +
                                    torch::mse_loss(q2_->forward(input).squeeze(1), target);
  critic_optimizer_->zero_grad();
  critic_loss.backward();
  critic_optimizer_->step();

  const auto [policy_actions, log_prob] = sampleWithLogProb(obs);
  const torch::Tensor actor_loss = (alpha * log_prob - minQ(q1_, q2_, obs, policy_actions)).mean();
  actor_optimizer_->zero_grad();
  actor_loss.backward();
  actor_optimizer_->step();

  const torch::Tensor alpha_loss = -(log_alpha_ * (log_prob.detach() + target_entropy_)).mean();
  alpha_optimizer_->zero_grad();
  alpha_loss.backward();
  alpha_optimizer_->step();

  {
    torch::NoGradGuard no_grad;
    for (auto [online, averaged] :
         {std::pair<Mlp*, Mlp*>{&q1_, &q1_target_}, {&q2_, &q2_target_}}) {
      auto source = (*online)->parameters();
      auto target_parameters = (*averaged)->parameters();
      for (size_t i = 0; i < source.size(); ++i) {
        target_parameters[i].mul_(1.0 - hyper_.polyak).add_(source[i], hyper_.polyak);
      }
    }
  }
  stats.critic_loss = critic_loss.item<double>();
  stats.actor_loss = actor_loss.item<double>();
  stats.alpha = alpha.item<double>();
  stats.entropy = -log_prob.mean().item<double>();
  return stats;
}

void SacAgent::save(torch::serialize::OutputArchive& archive) const {
  const std::pair<const char*, const Mlp*> networks[] = {{"actor", &actor_},
                                                         {"q1", &q1_},
                                                         {"q2", &q2_},
                                                         {"q1_target", &q1_target_},
                                                         {"q2_target", &q2_target_}};
  for (const auto& [name, net] : networks) {
    torch::serialize::OutputArchive sub;
    (*net)->save(sub);
    archive.write(name, sub);
  }
  archive.write("log_alpha", log_alpha_.detach());
  const std::pair<const char*, const torch::optim::Adam*> optimizers[] = {
      {"actor_optimizer", actor_optimizer_.get()},
      {"critic_optimizer", critic_optimizer_.get()},
      {"alpha_optimizer", alpha_optimizer_.get()}};
  for (const auto& [name, optimizer] : optimizers) {
    torch::serialize::OutputArchive sub;
    optimizer->save(sub);
    archive.write(name, sub);
  }
  archive.write("generator", generator_.get_state());
}

void SacAgent::load(torch::serialize::InputArchive& archive) {
  const std::pair<const char*, Mlp*> networks[] = {{"actor", &actor_},
                                                   {"q1", &q1_},
                                                   {"q2", &q2_},
                                                   {"q1_target", &q1_target_},
                                                   {"q2_target", &q2_target_}};
  for (const auto& [name, net] : networks) {
    torch::serialize::InputArchive sub;
    archive.read(name, sub);
    (*net)->load(sub);
  }
  torch::Tensor log_alpha;
  archive.read("log_alpha", log_alpha);
  {
    torch::NoGradGuard no_grad;
    log_alpha_.copy_(log_alpha);
  }
  const std::pair<const char*, torch::optim::Adam*> optimizers[] = {
      {"actor_optimizer", actor_optimizer_.get()},
      {"critic_optimizer", critic_optimizer_.get()},
      {"alpha_optimizer", alpha_optimizer_.get()}};
  for (const auto& [name, optimizer] : optimizers) {
    torch::serialize::InputArchive sub;
    archive.read(name, sub);
    optimizer->load(sub);
  }
  torch::Tensor generator_state;
  archive.read("generator", generator_state);
  generator_.set_state(generator_state);
}

void SacAgent::saveActor(const std::string& path) const { torch::save(actor_, path); }

void SacAgent::loadActor(const std::string& path) { torch::load(actor_, path); }

SacPolicy::SacPolicy(const std::string& actor_file, int obs_dim, int action_dim, int hidden)
    : actor_(Mlp(actorConfig(obs_dim, action_dim, hidden))), action_dim_(action_dim) {
  torch::load(actor_, actor_file);
  actor_->eval();
}

torch::Tensor SacPolicy::act(const torch::Tensor& observation, bool deterministic,
                             at::Generator& generator) {
  torch::NoGradGuard no_grad;
  const auto [mean, log_std] = meanAndLogStd(actor_, observation, action_dim_);
  if (deterministic) return torch::tanh(mean);
  return torch::tanh(mean + log_std.exp() * at::randn(mean.sizes(), generator, mean.options()));
}

}  // namespace hmd_planner
