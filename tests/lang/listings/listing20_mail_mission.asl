// Listing 20: mail robot mission definition.
mission(mission).
+!mission(Goal,Parameters)
   : Goal = 'collectAndDeliverMail' & Parameters = [Sender,Receiver]
   <- +mission(Goal,Parameters); !collectAndDeliverMail(Sender,Receiver);
      -mission(Goal,Parameters).
mission(collectAndDeliverMail).
+!collectAndDeliverMail(Sender,Receiver) <- !collectMail(Sender); !deliverMail(Receiver).
mission(collectMail).
+!collectMail(Sender) : not haveMail <- !navigate(Sender); +haveMail.
+!collectMail(Sender).
mission(deliverMail).
+!deliverMail(Receiver) : haveMail <- !navigate(Receiver); -haveMail.
+!deliverMail(Receiver).
