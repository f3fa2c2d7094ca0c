//! Independent pieces of work, each on a thread of its own: the GA seeds of one design, the
//! ends of the assumptions' ranges. Each piece is deterministic alone, so the answers, in
//! the order of the items, do not depend on the threads.

/// `work` of every item of `items`, each on its own thread; the first error, or
/// `panicked()` for a thread that panicked.
pub fn one_thread_each<T: Sync, R: Send, E: Send>(
    items: &[T],
    work: impl Fn(&T) -> Result<R, E> + Sync,
    panicked: impl Fn() -> E,
) -> Result<Vec<R>, E> {
    let work = &work;
    std::thread::scope(|scope| {
        let handles: Vec<_> = items
            .iter()
            .map(|item| scope.spawn(move || work(item)))
            .collect();
        handles
            .into_iter()
            .map(|handle| handle.join().unwrap_or_else(|_| Err(panicked())))
            .collect()
    })
}
