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

#[cfg(test)]
mod tests {
    use super::*;

    // Results in the items' order for any number of threads; on a pool's thread the items run on
    // that pool (its two threads), not on a pool of `jobs` built inside it.
    #[test]
    fn in_order_and_no_pool_inside_a_pool() {
        let items: Vec<usize> = (0..100).collect();
        let square = |i: usize| (i * i, rayon::current_num_threads());
        let alone = in_pool(3, items.clone(), &square);
        assert!(alone.iter().enumerate().all(|(i, &(sq, n))| sq == i * i && n == 3));
        let outer = rayon::ThreadPoolBuilder::new().num_threads(2).build().unwrap();
        let nested = outer.install(|| in_pool(8, items, &square));
        assert!(nested.iter().enumerate().all(|(i, &(sq, n))| sq == i * i && n == 2));
    }
}
