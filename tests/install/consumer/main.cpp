// Uses gur::fast from an installed tree: the built-in task and its contacts.
#include <gur/fast/task.hpp>

#include <cstdio>

int main() {
  const gur::fast::Task task = gur::fast::default_task();
  const auto contacts = gur::fast::enumerate_contacts(task);
  if (contacts.size() != 64) {
    std::printf("expected 64 basic contacts, got %zu\n", contacts.size());
    return 1;
  }
  std::printf("consumer: %s has %zu basic contacts, first %s\n", task.name.c_str(), contacts.size(),
              gur::fast::label(contacts.front()).c_str());
  return 0;
}
