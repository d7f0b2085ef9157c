// vtkRuppertAdoptedArrays.cxx — see the header.
#include "vtkRuppertAdoptedArrays.h"

#include <mutex>
#include <unordered_map>

namespace vtkRuppertAdoptedArrays
{

namespace
{

// The vectors VTK arrays hold, by buffer address. Arrays may be freed from
// any thread, and after main returns (static smart pointers): the table is
// never destroyed.
struct Table
{
  std::mutex lock;
  std::unordered_map<const void*, std::unique_ptr<Held>> held;
};

Table& table()
{
  static Table* const instance = new Table;
  return *instance;
}

void release(void* address)
{
  std::unique_ptr<Held> freed;
  {
    Table& t = table();
    const std::lock_guard<std::mutex> guard(t.lock);
    const auto found = t.held.find(address);
    if (found == t.held.end())
    {
      return;
    }
    freed = std::move(found->second);
    t.held.erase(found);
  }
  // freed goes out of scope here, outside the lock: the buffer is released.
}

} // namespace

FreeFunction keep(const void* address, std::unique_ptr<Held> held)
{
  Table& t = table();
  const std::lock_guard<std::mutex> guard(t.lock);
  t.held[address] = std::move(held);
  return &release;
}

} // namespace vtkRuppertAdoptedArrays
