; Blocks: a goal that needs a block that is not there is a relaxed dead end.
(define (problem cycle)
  (:domain blocks)
  (:objects a b - block)
  (:init (clear a) (clear b) (ontable a) (ontable b) (handempty))
  (:goal (and (on a b) (on b a))))
