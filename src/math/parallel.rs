//! Mapping independent items across the machine's cores with scoped
//! threads (std only, so the pure stages stay free of any runtime): the
//! orientation space's per-shape builds and per-key-view depth corrections.

use std::thread;

/// `f` of every item, in order, the items dealt round-robin to as many
/// threads as the machine has cores (at most one per item). One core, or
/// one item: no thread is started. A panic in `f` is re-raised here.
pub fn parallel_map<T: Send, R: Send>(items: Vec<T>, f: impl Fn(T) -> R + Sync) -> Vec<R> {
    let threads = thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(items.len());
    if threads <= 1 {
        return items.into_iter().map(f).collect();
    }
    let count = items.len();
    let mut dealt: Vec<Vec<(usize, T)>> = (0..threads).map(|_| Vec::new()).collect();
    for (i, item) in items.into_iter().enumerate() {
        dealt[i % threads].push((i, item));
    }
    let f = &f;
    let mut results: Vec<Option<R>> = (0..count).map(|_| None).collect();
    thread::scope(|scope| {
        let handles: Vec<_> = dealt
            .into_iter()
            .map(|share| {
                scope.spawn(move || {
                    share
                        .into_iter()
                        .map(|(i, item)| (i, f(item)))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        for handle in handles {
            match handle.join() {
                Ok(done) => {
                    for (i, r) in done {
                        results[i] = Some(r);
                    }
                }
                Err(panic) => std::panic::resume_unwind(panic),
            }
        }
    });
    results.into_iter().flatten().collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_come_back_in_order_whatever_the_thread() {
        let squares = parallel_map((0..1000u64).collect(), |x| x * x);
        assert_eq!(squares, (0..1000u64).map(|x| x * x).collect::<Vec<_>>());
        assert_eq!(parallel_map(Vec::<u8>::new(), |x| x), Vec::<u8>::new());
        assert_eq!(parallel_map(vec![7], |x| x + 1), vec![8]);
    }

    #[test]
    fn items_may_be_exclusive_borrows() {
        let mut cells = vec![vec![0u8; 4]; 9];
        let lens = parallel_map(cells.iter_mut().collect(), |c| {
            c[0] = 1;
            c.len()
        });
        assert_eq!(lens, vec![4; 9]);
        assert!(cells.iter().all(|c| c[0] == 1));
    }
}
