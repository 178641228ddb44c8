; A goal tower whose bottom block c stands on u, which the tower needs higher up: c must leave u
; before anything is stacked on c. Initially one tower, top to bottom: d k c u b; a on the table.
; Goal, bottom to top: c d a u k b.
(define (problem foundation)
  (:domain blocks)
  (:objects a b c d k u - block)
  (:init (clear d) (on d k) (on k c) (on c u) (on u b) (ontable b) (clear a) (ontable a) (handempty))
  (:goal (and (on d c) (on a d) (on u a) (on k u) (on b k))))
