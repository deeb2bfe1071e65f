// Uses gur::fast from an installed tree through its umbrella header: the
// built-in task, its contacts and one estimator.
#include <gur/fast.hpp>

#include <cstdio>

int main() {
  const gur::fast::Task task = gur::fast::default_task();
  const auto contacts = gur::fast::enumerate_contacts(task);
  if (contacts.size() != 64) {
    std::printf("expected 64 basic contacts, got %zu\n", contacts.size());
    return 1;
  }
  const gur::fast::EstimatorCreated made =
      gur::fast::ContactEstimator::create(task, contacts.front());
  if (!made) {
    std::printf("no estimator for %s: %s\n", gur::fast::label(contacts.front()).c_str(),
                made.message.c_str());
    return 1;
  }
  std::printf("consumer: %s has %zu basic contacts, first %s (beta_max %.3g)\n", task.name.c_str(),
              contacts.size(), gur::fast::label(contacts.front()).c_str(),
              made.estimator->beta_max().value.value);
  return 0;
}
