//! Undo and redo by snapshots: every step keeps the whole document as it
//! was before. Scenes are small (the turtle is 20 kB), so a snapshot per
//! step is cheaper to get right than an inverse per command, and any edit
//! — however it was made — undoes exactly.
//!
//! One gesture (a drag, a typed value while its field has focus) is one
//! step: [`History::begin_gesture`] keeps the state before it, the edits
//! of the gesture change the document freely, and [`History::end_gesture`]
//! records one step if the document changed; [`History::abort_gesture`]
//! (Escape) puts the document back as the gesture found it.

/// Steps kept; older ones are forgotten.
pub const HISTORY_LIMIT: usize = 200;

/// The undo and redo stacks of a document of type `T`.
#[derive(Clone, Debug)]
pub struct History<T> {
    undo: Vec<T>,
    redo: Vec<T>,
    gesture: Option<T>,
}

impl<T> Default for History<T> {
    fn default() -> Self {
        Self {
            undo: Vec::new(),
            redo: Vec::new(),
            gesture: None,
        }
    }
}

impl<T: Clone + PartialEq> History<T> {
    /// Records one step whose state before was `before`; clears the redo stack.
    pub fn record(&mut self, before: T) {
        self.undo.push(before);
        if self.undo.len() > HISTORY_LIMIT {
            self.undo.remove(0);
        }
        self.redo.clear();
    }

    /// Starts a gesture at `current` (nothing happens if one is under way).
    pub fn begin_gesture(&mut self, current: &T) {
        if self.gesture.is_none() {
            self.gesture = Some(current.clone());
        }
    }

    /// Whether a gesture is under way.
    pub fn in_gesture(&self) -> bool {
        self.gesture.is_some()
    }

    /// Ends the gesture: one step if `current` differs from where it began.
    pub fn end_gesture(&mut self, current: &T) {
        if let Some(before) = self.gesture.take()
            && before != *current
        {
            self.record(before);
        }
    }

    /// Aborts the gesture: `current` goes back to where it began, and no
    /// step is recorded; `false` when no gesture was under way.
    pub fn abort_gesture(&mut self, current: &mut T) -> bool {
        match self.gesture.take() {
            Some(before) => {
                *current = before;
                true
            }
            None => false,
        }
    }

    /// Goes one step back: `current` becomes the state before the last step.
    pub fn undo(&mut self, current: &mut T) -> bool {
        self.end_gesture(current);
        let Some(before) = self.undo.pop() else {
            return false;
        };
        self.redo.push(std::mem::replace(current, before));
        true
    }

    /// Goes one step forward again.
    pub fn redo(&mut self, current: &mut T) -> bool {
        self.end_gesture(current);
        let Some(after) = self.redo.pop() else {
            return false;
        };
        self.undo.push(std::mem::replace(current, after));
        true
    }

    /// Steps that can be undone and redone.
    pub fn depth(&self) -> (usize, usize) {
        (self.undo.len(), self.redo.len())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn undo_and_redo_walk_the_steps_and_a_new_step_drops_the_redo() {
        let mut h = History::default();
        let mut doc = 1;
        h.record(doc);
        doc = 2;
        h.record(doc);
        doc = 3;
        assert!(h.undo(&mut doc) && doc == 2);
        assert!(h.undo(&mut doc) && doc == 1);
        assert!(!h.undo(&mut doc) && doc == 1);
        assert!(h.redo(&mut doc) && doc == 2);
        h.record(doc);
        doc = 10;
        assert!(!h.redo(&mut doc));
        assert!(h.undo(&mut doc) && doc == 2);
    }

    #[test]
    fn a_gesture_is_one_step_and_an_unchanged_one_none() {
        let mut h = History::default();
        let mut doc = 0;
        h.begin_gesture(&doc);
        for x in 1..=5 {
            h.begin_gesture(&doc); // a second begin keeps the first state
            doc = x;
        }
        h.end_gesture(&doc);
        assert_eq!(h.depth(), (1, 0));
        assert!(h.undo(&mut doc) && doc == 0);
        h.begin_gesture(&doc);
        h.end_gesture(&doc);
        assert_eq!(h.depth(), (0, 1), "a click without a change is no step");
    }

    #[test]
    fn an_aborted_gesture_restores_where_it_began_and_records_nothing() {
        let mut h = History::default();
        let mut doc = 7;
        h.record(6);
        h.begin_gesture(&doc);
        doc = 8;
        doc += 1;
        assert!(h.abort_gesture(&mut doc));
        assert_eq!(doc, 7);
        assert_eq!(h.depth(), (1, 0), "the step before stays, none is added");
        assert!(!h.in_gesture());
        assert!(!h.abort_gesture(&mut doc), "nothing to abort");
        assert_eq!(doc, 7);
    }
}
