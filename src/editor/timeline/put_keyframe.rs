//! One keyframe put into one track: a keyframe already at its time is
//! replaced, else the keyframe is inserted in time order.

use crate::scene::format::KeyDef;

/// Keys closer in time than this are the same key.
pub const SAME_KEYFRAME_TIME: f64 = 1e-6;

/// Puts `key` into `keys` (in time order): a key already at its time is
/// replaced, keeping what `keep` copies from it; else it is inserted.
pub fn put_keyframe<K>(
    keys: &mut Vec<K>,
    time_of: impl Fn(&K) -> f64,
    key: K,
    keep: impl FnOnce(&K, &mut K),
) {
    match keys
        .iter()
        .position(|k| (time_of(k) - time_of(&key)).abs() < SAME_KEYFRAME_TIME)
    {
        Some(i) => {
            let mut key = key;
            keep(&keys[i], &mut key);
            keys[i] = key;
        }
        None => {
            let i = keys.partition_point(|k| time_of(k) < time_of(&key));
            keys.insert(i, key);
        }
    }
}

/// A key of `value` at `time` in a scalar track ([`put_keyframe`]): one already
/// there takes the value and keeps its interpolation and path.
pub fn put_value_keyframe(keys: &mut Vec<KeyDef>, time: f64, value: f64) {
    let key = KeyDef::new(time, value, Default::default());
    put_keyframe(
        keys,
        |k| k.time,
        key,
        |old, new| {
            new.interpolation = old.interpolation;
            new.path = old.path;
        },
    );
}
