//! The one thread pool of every loop that multiplies runs (a fleet, a GM sweep, uncertainty
//! samples): results in the items' order whatever the threads'.

use rayon::prelude::*;

/// Run `work` on every item on a pool of `jobs` threads, results in the items' order whatever
/// the threads' (so the outcome never depends on `jobs`): the one pool of every loop that
/// multiplies runs — a fleet, a GM sweep. Without a pool (it could not be built) the items run
/// in turn on this thread.
///
/// Called from a thread of a pool already (a loop inside a loop, or a caller that keeps one pool
/// for a whole run), the items run on that pool and `jobs` is not used: no pool inside a pool.
pub fn in_pool<I: Send, T: Send>(jobs: usize, items: Vec<I>, work: &(dyn Fn(I) -> T + Sync)) -> Vec<T> {
    if rayon::current_thread_index().is_some() {
        return items.into_par_iter().map(work).collect();
    }
    match rayon::ThreadPoolBuilder::new().num_threads(jobs.max(1)).build() {
        Ok(pool) => pool.install(|| items.into_par_iter().map(work).collect()),
        Err(_) => items.into_iter().map(work).collect(),
    }
}
